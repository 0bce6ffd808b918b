// Tests of lib/membrane/elasticity: the paper's laws (eqs. 1, 2), exact nodal
// forces, uniaxial tension against the closed forms of Barthès-Biesel, Diaz &
// Dhenin (J. Fluid Mech. 2002, eqs. 2.5-2.8: tensions per unit deformed
// length), isotropic inflation, small-strain moduli, inversion/degeneracy.
#include "membrane/elasticity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "membrane/checks.hpp"

using namespace softpair::membrane;
using softpair::membrane::checks::affine;
using softpair::membrane::checks::rotation;

namespace {

const Vec3 X0(0.0, 0.0, 0.0), X1(1.0, 0.0, 0.0), X2(0.3, 0.8, 0.0);  // scalene, in the xy plane

// F = -∂E/∂x_n by central differences of elementEnergy.
std::array<Vec3, 3> fdElement(const ElasticLaw& law, const ReferenceTriangle& r, std::array<Vec3, 3> x,
                              double h) {
  std::array<Vec3, 3> F;
  for (int n = 0; n < 3; ++n)
    for (int a = 0; a < 3; ++a) {
      const double s = x[n][a];
      x[n][a] = s + h;
      const double ep = elementEnergy(law, r, x[0], x[1], x[2]);
      x[n][a] = s - h;
      const double em = elementEnergy(law, r, x[0], x[1], x[2]);
      x[n][a] = s;
      F[n][a] = -(ep - em) / (2 * h);
    }
  return F;
}

using checks::Tensions;
Tensions stretchTensions(const ElasticLaw& law, double l1, double l2) { return checks::stretchTensions(law, X0, X1, X2, l1, l2); }
double lateralStretch(const ElasticLaw& law, double l1) { return checks::lateralStretch(law, X0, X1, X2, l1); }

}  // namespace

TEST(ElasticLaw, DensitiesMatchPaperEquations) {
  const double ks = 2.0, ka = 5.0, I1 = 0.3, I2 = -0.2;
  const auto sk = ElasticLaw::skalak(ks, ka);
  const auto nh = ElasticLaw::neoHookean(ks);
  EXPECT_DOUBLE_EQ(sk.energyDensity(I1, I2), ks / 12 * (I1 * I1 + 2 * I1 - 2 * I2) + ka / 12 * I2 * I2);
  EXPECT_DOUBLE_EQ(nh.energyDensity(I1, I2), ks / 6 * (I1 - 1 + 1 / (I2 + 1)));
  EXPECT_EQ(sk.energyDensity(0, 0), 0.0);
  EXPECT_EQ(nh.energyDensity(0, 0), 0.0);
  // Derivatives against central differences of the density.
  for (const auto& law : {sk, nh}) {
    double w1, w2;
    law.energyDensityDerivatives(I1, I2, w1, w2);
    const double h = 1e-6;
    EXPECT_NEAR(w1, (law.energyDensity(I1 + h, I2) - law.energyDensity(I1 - h, I2)) / (2 * h), 1e-8);
    EXPECT_NEAR(w2, (law.energyDensity(I1, I2 + h) - law.energyDensity(I1, I2 - h)) / (2 * h), 1e-8);
  }
  EXPECT_THROW(ElasticLaw::skalak(-1, 1).validate(), std::invalid_argument);
  EXPECT_THROW(ElasticLaw::skalak(1, -1).validate(), std::invalid_argument);
  EXPECT_NO_THROW(ElasticLaw::neoHookean(1).validate());
  EXPECT_EQ(parseLawKind("skalak"), LawKind::Skalak);
  EXPECT_EQ(parseLawKind("neo-hookean"), LawKind::NeoHookean);
  EXPECT_THROW(parseLawKind("hooke"), std::invalid_argument);
}

TEST(Element, RestIsStressFreeAndRigidMotionsToo) {
  const auto r = makeReference(X0, X1, X2);
  EXPECT_NEAR(r.area, 0.5 * 0.8, 1e-15);
  const auto law = ElasticLaw::skalak(1.0, 2.0);
  const auto R = rotation(1.1, Vec3(0.3, -1.0, 0.5));
  const Vec3 t(10.0, -3.0, 2.0);
  for (const auto& Q : {Eigen::Matrix3d::Identity().eval(), R}) {
    const auto ef = elementForces(law, r, Q * X0 + t, Q * X1 + t, Q * X2 + t);
    EXPECT_NEAR(ef.inv.I1, 0.0, 1e-14);
    EXPECT_NEAR(ef.inv.I2, 0.0, 1e-14);
    EXPECT_NEAR(ef.energy, 0.0, 1e-15);
    for (const auto& f : ef.force) EXPECT_LT(f.norm(), 1e-14);
  }
}

TEST(Element, ForcesAreExactGradientAndBalanced) {
  const auto r = makeReference(X0, X1, X2);
  // A large, general deformation out of the plane.
  const std::array<Vec3, 3> x{Vec3(0.1, -0.05, 0.2), Vec3(1.6, 0.2, -0.1), Vec3(0.2, 0.9, 0.5)};
  for (const auto& law : {ElasticLaw::skalak(1.0, 2.0), ElasticLaw::skalak(3.0, 0.5), ElasticLaw::neoHookean(1.0)}) {
    const auto ef = elementForces(law, r, x[0], x[1], x[2]);
    EXPECT_NEAR(ef.energy, elementEnergy(law, r, x[0], x[1], x[2]), 1e-15);
    const auto fd = fdElement(law, r, x, 1e-6);
    double err = 0, scale = 0;
    for (int n = 0; n < 3; ++n) {
      err = std::max(err, (fd[n] - ef.force[n]).norm());
      scale = std::max(scale, ef.force[n].norm());
    }
    std::printf("[elem FD] %-11s rel. error %.2e\n", name(law.kind), err / scale);
    EXPECT_LT(err / scale, 1e-8);
    const Vec3 net = ef.force[0] + ef.force[1] + ef.force[2];
    Vec3 torque = Vec3::Zero();
    for (int n = 0; n < 3; ++n) torque += x[n].cross(ef.force[n]);
    EXPECT_LT(net.norm(), 1e-14 * scale);
    EXPECT_LT(torque.norm(), 1e-13 * scale);
  }
}

// Uniaxial tension of one element with T2 = 0. Closed forms (Gs = κs/3, C = κα/κs):
//   neo-Hookean λ2 = λ1^(-1/2), T1/Gs = (λ1³ - 1)/λ1^(3/2);
//   Skalak λ2² = (1 + Cλ1²)/(1 + Cλ1⁴),
//          T1 = (Gs/λ2)[λ1(λ1² - 1) + Cλ1λ2²(λ1²λ2² - 1)].
// A single linear element deforms homogeneously, so the discrete result must
// equal the continuum one to round-off, far inside the 1 % of the brief.
TEST(Element, UniaxialTensionMatchesClosedForms) {
  const double ks = 1.7;
  const double Gs = ks / 3;
  for (double C : {0.0, 1.0, 2.0, 10.0}) {
    const auto law = C == 0.0 ? ElasticLaw::neoHookean(ks) : ElasticLaw::skalak(ks, C * ks);
    double worstL2 = 0, worstT1 = 0, worstT1e = 0;
    for (double l1 = 1.05; l1 <= 2.0 + 1e-12; l1 += 0.05) {
      double l2a, T1a;
      if (C == 0.0) {
        l2a = 1 / std::sqrt(l1);
        T1a = Gs * (l1 * l1 * l1 - 1) / std::pow(l1, 1.5);
      } else {
        l2a = std::sqrt((1 + C * l1 * l1) / (1 + C * l1 * l1 * l1 * l1));
        T1a = Gs / l2a * (l1 * (l1 * l1 - 1) + C * l1 * l2a * l2a * (l1 * l1 * l2a * l2a - 1));
      }
      const double l2 = lateralStretch(law, l1);
      const auto T = stretchTensions(law, l1, l2);
      // T1 once more from the energy alone: (1/λ2) ∂w/∂λ1 by central differences.
      const auto r = makeReference(X0, X1, X2);
      auto w = [&](double a) {
        const Vec3 s(a, l2, 1.0);
        return elementEnergy(law, r, X0.cwiseProduct(s), X1.cwiseProduct(s), X2.cwiseProduct(s)) / r.area;
      };
      const double h = 1e-6;
      const double T1e = (w(l1 + h) - w(l1 - h)) / (2 * h) / l2;
      worstL2 = std::max(worstL2, std::abs(l2 / l2a - 1));
      worstT1 = std::max(worstT1, std::abs(T.T1 / T1a - 1));
      worstT1e = std::max(worstT1e, std::abs(T1e / T1a - 1));
      EXPECT_NEAR(l2, l2a, 1e-9 * l2a) << "C = " << C << " l1 = " << l1;
      EXPECT_NEAR(T.T1, T1a, 1e-8 * T1a) << "C = " << C << " l1 = " << l1;
      EXPECT_NEAR(T1e, T1a, 1e-6 * T1a) << "C = " << C << " l1 = " << l1;
    }
    std::printf("[uniaxial] %s C=%g, l1 in [1.05, 2]: max rel err lambda2 %.1e, T1(forces) %.1e, T1(energy FD) %.1e\n",
                C == 0.0 ? "neo-Hookean" : "Skalak", C, worstL2, worstT1, worstT1e);
  }
}

// Small strains: simple shear γ gives w ≈ Gs γ²/2; isotropic strain ε gives
// w ≈ 2K ε² (w = (K/2)(ΔA/A)², ΔA/A ≈ 2ε) with K = areaModulus().
TEST(Element, SmallStrainModuli) {
  const auto r = makeReference(X0, X1, X2);
  for (const auto& law : {ElasticLaw::skalak(1.0, 2.0), ElasticLaw::neoHookean(1.0)}) {
    const double g = 1e-4;
    Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
    S(0, 1) = g;
    const double ws = elementEnergy(law, r, S * X0, S * X1, S * X2) / r.area;
    EXPECT_NEAR(ws / (law.shearModulus() * g * g / 2), 1.0, 1e-3) << name(law.kind);
    const double e = 1e-5;
    const double wi = elementEnergy(law, r, (1 + e) * X0, (1 + e) * X1, (1 + e) * X2) / r.area;
    EXPECT_NEAR(wi / (2 * law.areaModulus() * e * e), 1.0, 1e-3) << name(law.kind);
  }
  EXPECT_DOUBLE_EQ(ElasticLaw::skalak(1.0, 2.0).areaModulus(), 5.0 / 3.0);
}

// Isotropic inflation by λ: every flat element has I1 = 2(λ² - 1), I2 = λ⁴ - 1,
// so E = A_mesh w exactly and → 4πa² w(I1, I2) as the mesh is refined.
TEST(Element, IsotropicInflationOfSphere) {
  const double a = 7.0;
  const Vec3 c(1, 2, 3);
  for (int k : {3, 4}) {
    const Mesh m = icosphere(k, a, c);
    double Amesh = 0;
    std::vector<ReferenceTriangle> ref;
    for (const auto& f : m.faces) {
      ref.push_back(makeReference(m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]));
      Amesh += ref.back().area;
    }
    for (const auto& law : {ElasticLaw::skalak(1.0, 2.0), ElasticLaw::neoHookean(1.0)}) {
      for (double lam : {1.05, 1.3, 2.0}) {
        const auto x = affine(m.vertices, lam * Eigen::Matrix3d::Identity(), c);
        double E = 0, virial = 0;
        for (size_t i = 0; i < m.faces.size(); ++i) {
          const Face& f = m.faces[i];
          const auto ef = elementForces(law, ref[i], x[f[0]], x[f[1]], x[f[2]]);
          EXPECT_NEAR(ef.inv.I1, 2 * (lam * lam - 1), 1e-12);
          EXPECT_NEAR(ef.inv.I2, std::pow(lam, 4) - 1, 1e-11);
          E += ef.energy;
          for (int n = 0; n < 3; ++n) virial += ef.force[n].dot(x[f[n]] - c);
        }
        const double I1 = 2 * (lam * lam - 1), I2 = std::pow(lam, 4) - 1;
        const double w = law.energyDensity(I1, I2);
        EXPECT_NEAR(E, Amesh * w, 1e-11 * E);
        const double Esphere = 4 * std::numbers::pi * a * a * w;
        const double rel = E / Esphere - 1;
        if (lam == 2.0)
          std::printf("[inflation] %-11s k=%d (%5d faces) lambda=%.2f: E/(4 pi a^2 w) - 1 = %.3e\n",
                      name(law.kind), k, m.numFaces(), lam, rel);
        EXPECT_LT(std::abs(rel), k == 3 ? 6e-3 : 1.5e-3);
        // Virial: -Σ F·(x - c) = λ dE/dλ, dE/dλ = A_mesh (w1 dI1/dλ + w2 dI2/dλ).
        double w1, w2;
        law.energyDensityDerivatives(I1, I2, w1, w2);
        const double dEdl = Amesh * (w1 * 4 * lam + w2 * 4 * lam * lam * lam);
        EXPECT_NEAR(-virial, lam * dEdl, 1e-10 * std::abs(lam * dEdl));
      }
    }
  }
}

TEST(Element, InvertedAndDegenerateAreDetected) {
  const auto r = makeReference(X0, X1, X2);
  const Vec3 n0 = r.normal;
  EXPECT_EQ(classifyElement(r, X0, X1, X2, n0), ElementState::Ok);
  // Node 2 mirrored through the edge 0-1: same I1, I2, opposite normal.
  const Vec3 X2m(X2.x(), -X2.y(), 0.0);
  const auto a = strainInvariants(r, X0, X1, X2m);
  EXPECT_NEAR(a.I1, 0.0, 1e-14);  // invisible to the invariants (pitfalls.md)
  EXPECT_NEAR(a.I2, 0.0, 1e-14);
  EXPECT_EQ(classifyElement(r, X0, X1, X2m, n0), ElementState::Inverted);
  EXPECT_EQ(classifyElement(r, X0, X1, 0.5 * (X0 + X1), n0), ElementState::Degenerate);
  EXPECT_EQ(classifyElement(r, X0, X1, Vec3(NAN, 0, 0), n0), ElementState::Degenerate);
  EXPECT_THROW(makeReference(X0, X1, 2.0 * X1), std::invalid_argument);
}
