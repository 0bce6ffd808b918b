#include "analysis/stokes_drag.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace softpair::analysis {

namespace {
constexpr double kPi = 3.141592653589793;
constexpr double kPhiMax = 0.125;
}  // namespace

double periodicDragFactor(double phi) {
  if (!(phi >= 0 && phi <= kPhiMax))
    throw std::invalid_argument("periodicDragFactor: volume fraction " + std::to_string(phi) + " outside [0, 0.125]");
  const double c = std::cbrt(phi);
  const double c2 = c * c, c3 = c2 * c, c6 = c3 * c3, c8 = c6 * c2, c10 = c8 * c2;
  return 1 / (1 - 1.7601 * c + c3 - 1.5593 * c6 + 3.9799 * c8 - 3.0734 * c10);
}

double hydrodynamicRadius(double force, double velocity, double viscosity, double period) {
  if (!(force > 0 && velocity > 0 && viscosity > 0 && period > 0))
    throw std::invalid_argument("hydrodynamicRadius: force, velocity, viscosity and period must be positive");
  // R K(phi(R)) grows monotonically with R: bisect F/(6 pi mu U) = R K.
  const double target = force / (6 * kPi * viscosity * velocity);
  const double rmax = period * std::cbrt(3 * kPhiMax / (4 * kPi));
  auto g = [&](double r) { return r * periodicDragFactor(4 * kPi * r * r * r / (3 * period * period * period)) - target; };
  if (g(rmax) < 0) throw std::invalid_argument("hydrodynamicRadius: drag too large for a volume fraction <= 0.125");
  double lo = 0, hi = rmax;
  for (int it = 0; it < 200 && hi - lo > 1e-14 * rmax; ++it) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace softpair::analysis
