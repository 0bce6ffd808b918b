#pragma once
// Verification helpers shared by the membrane tests and the membrane rung of
// the validation ladder: reproducible perturbations, central
// finite differences of an energy, rigid motions.
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "membrane/elasticity.hpp"
#include "membrane/mesh.hpp"

namespace softpair::membrane::checks {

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

// Element (X0, X1, X2 in the xy plane) stretched by diag(l1, l2, 1): generalised forces ∂E/∂λ from the nodal forces,
// ∂E/∂λ1 = Σ ∂E/∂x_n · ∂x_n/∂λ1 = -Σ F_n,x X_n,x (likewise for λ2).
struct Tensions {
  double T1, T2;  // per unit deformed length
};
inline Tensions stretchTensions(const ElasticLaw& law, const Vec3& X0, const Vec3& X1, const Vec3& X2, double l1,
                                double l2) {
  const auto r = makeReference(X0, X1, X2);
  const Vec3 s(l1, l2, 1.0);
  const Vec3 x0 = X0.cwiseProduct(s), x1 = X1.cwiseProduct(s), x2 = X2.cwiseProduct(s);
  const auto ef = elementForces(law, r, x0, x1, x2);
  const std::array<Vec3, 3> X{X0, X1, X2};
  double dEdl1 = 0, dEdl2 = 0;
  for (int n = 0; n < 3; ++n) {
    dEdl1 -= ef.force[n].x() * X[n].x();
    dEdl2 -= ef.force[n].y() * X[n].y();
  }
  // T1 = (1/λ2) ∂w/∂λ1, T2 = (1/λ1) ∂w/∂λ2, w = E/A0.
  return {dEdl1 / (r.area * l2), dEdl2 / (r.area * l1)};
}

// λ2 with T2(λ1, λ2) = 0 by bisection (T2 increases with λ2 for both laws).
inline double lateralStretch(const ElasticLaw& law, const Vec3& X0, const Vec3& X1, const Vec3& X2, double l1) {
  double lo = 0.05, hi = 1.5;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (stretchTensions(law, X0, X1, X2, l1, mid).T2 > 0) hi = mid; else lo = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace softpair::membrane::checks
