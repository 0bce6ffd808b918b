#pragma once
// Helpers shared by the membrane tests: reproducible perturbations, central
// finite differences of an energy, rigid motions.
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "membrane/mesh.hpp"

namespace softpair::membrane::testing {

// Every vertex displaced by a uniform random vector in [-amp, amp]^3 (fixed seed).
inline std::vector<Vec3> perturbed(const std::vector<Vec3>& x, double amp, unsigned seed = 12345) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-amp, amp);
  std::vector<Vec3> y = x;
  for (auto& v : y) v += Vec3(u(rng), u(rng), u(rng));
  return y;
}

// Affine map x -> c + A (x - c) of all positions.
inline std::vector<Vec3> affine(const std::vector<Vec3>& x, const Eigen::Matrix3d& A,
                                const Vec3& c = Vec3::Zero()) {
  std::vector<Vec3> y = x;
  for (auto& v : y) v = c + A * (v - c);
  return y;
}

inline Eigen::Matrix3d rotation(double angle, const Vec3& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// -∇E by central differences with step h, for every vertex component.
inline std::vector<Vec3> fdForces(const std::function<double(const std::vector<Vec3>&)>& energy,
                                  std::vector<Vec3> x, double h) {
  std::vector<Vec3> F(x.size(), Vec3::Zero());
  for (size_t i = 0; i < x.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      const double x0 = x[i][a];
      x[i][a] = x0 + h;
      const double ep = energy(x);
      x[i][a] = x0 - h;
      const double em = energy(x);
      x[i][a] = x0;
      F[i][a] = -(ep - em) / (2 * h);
    }
  return F;
}

inline double maxNorm(const std::vector<Vec3>& F) {
  double m = 0;
  for (const auto& f : F) m = std::max(m, f.norm());
  return m;
}

// max_i |F_i - G_i| / max_i |F_i|
inline double relativeError(const std::vector<Vec3>& F, const std::vector<Vec3>& G) {
  double m = 0;
  for (size_t i = 0; i < F.size(); ++i) m = std::max(m, (F[i] - G[i]).norm());
  return m / maxNorm(F);
}

inline Vec3 netForce(const std::vector<Vec3>& F) {
  Vec3 s = Vec3::Zero();
  for (const auto& f : F) s += f;
  return s;
}

// Σ (x_i - c) × F_i about c (the torque of a force set with zero sum does not depend on c).
inline Vec3 netTorque(const std::vector<Vec3>& x, const std::vector<Vec3>& F, const Vec3& c) {
  Vec3 s = Vec3::Zero();
  for (size_t i = 0; i < x.size(); ++i) s += (x[i] - c).cross(F[i]);
  return s;
}

}  // namespace softpair::membrane::testing
