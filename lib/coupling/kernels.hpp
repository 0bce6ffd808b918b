#pragma once
// Immersed-boundary kernels phi(r), r in lattice spacings; the 3-D weight of
// a node is phi(dx) phi(dy) phi(dz). The paper uses Peskin's 3-point kernel
// (Roma, Peskin & Berger 1999); the 2-point (linear) and 4-point (Peskin 2002,
// eq. 6.27) kernels are selectable. Kernel width changes a capsule's effective
// radius (Krueger et al. 2011): every result states its kernel.
#include <cmath>
#include <string>

namespace softpair::coupling {

enum class Kernel { TwoPoint, ThreePoint, FourPoint };

Kernel parseKernel(const std::string& s);  // "2pt" | "3pt" | "4pt", throws
const char* name(Kernel k);

// Half-width of the support in lattice spacings: phi(r) = 0 for |r| >= it.
constexpr double supportRadius(Kernel k) {
  return k == Kernel::TwoPoint ? 1.0 : k == Kernel::ThreePoint ? 1.5 : 2.0;
}

inline double phi2(double r) {
  const double a = std::fabs(r);
  return a < 1 ? 1 - a : 0;
}

inline double phi3(double r) {
  const double a = std::fabs(r);
  if (a <= 0.5) return (1 + std::sqrt(1 - 3 * a * a)) / 3;
  if (a < 1.5) {
    const double b = 1 - a;
    return (5 - 3 * a - std::sqrt(std::fmax(0.0, 1 - 3 * b * b))) / 6;
  }
  return 0;
}

inline double phi4(double r) {
  const double a = std::fabs(r);
  if (a <= 1) return (3 - 2 * a + std::sqrt(1 + 4 * a - 4 * a * a)) / 8;
  if (a < 2) return (5 - 2 * a - std::sqrt(std::fmax(0.0, -7 + 12 * a - 4 * a * a))) / 8;
  return 0;
}

inline double phi(Kernel k, double r) {
  switch (k) {
    case Kernel::TwoPoint: return phi2(r);
    case Kernel::ThreePoint: return phi3(r);
    default: return phi4(r);
  }
}

}  // namespace softpair::coupling
