#include "analysis/duct_flow.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace softpair::analysis {

double rectangularDuctVelocity(double s, double l, double bs, double bl, double G, double mu) {
  if (bs > bl) throw std::invalid_argument("rectangularDuctVelocity: bs must be the shorter half-width");
  const double pi = std::numbers::pi;
  const double parabola = G / (2 * mu) * (bs * bs - s * s);
  const double al = std::fabs(l);
  double correction = 0;
  for (int n = 1; n < 200001; n += 2) {
    const double k = n * pi / (2 * bs);
    // cosh(k l)/cosh(k bl) without overflow.
    const double ratio = std::exp(k * (al - bl)) * (1 + std::exp(-2 * k * al)) / (1 + std::exp(-2 * k * bl));
    const double term = ((n / 2) % 2 ? -1.0 : 1.0) / (double(n) * n * n) * ratio * std::cos(k * s);
    correction += term;
    if (ratio / (double(n) * n * n) < 1e-18) break;
  }
  return parabola - 16 * G * bs * bs / (mu * pi * pi * pi) * correction;
}

}  // namespace softpair::analysis
