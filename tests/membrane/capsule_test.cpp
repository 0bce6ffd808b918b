// Tests of lib/membrane/capsule: total forces are the exact gradient of the
// total energy (finite differences, brief: ≤ 1e-6 relative) for each law and
// term, balance (net force and torque), rigid-motion invariance, inversion
// reporting with the element index, accumulation and determinism.
#include "membrane/capsule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "membrane/checks.hpp"

using namespace softpair::membrane;
using namespace softpair::membrane::checks;

namespace {

constexpr double kA = 5.0;  // radius

// The k = 3 icosphere (1280 faces), stretched anisotropically (large strains,
// so the nonlinear terms of the laws matter) and randomly perturbed.
std::vector<Vec3> deformed(const Mesh& m) {
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  S(0, 0) = 1.3;
  S(2, 2) = 0.85;
  S(0, 2) = 0.1;
  return perturbed(affine(m.vertices, S), 0.12 * meanEdgeLength(m), 2024);
}

struct Case {
  const char* label;
  CapsuleParams params;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"Skalak (C=2)", {ElasticLaw::skalak(1.0, 2.0), 0.0, BendingReference::RestShape, 0.0}});
  c.push_back({"neo-Hookean", {ElasticLaw::neoHookean(1.0), 0.0, BendingReference::RestShape, 0.0}});
  c.push_back({"bending only", {ElasticLaw::skalak(0.0, 0.0), 0.5, BendingReference::RestShape, 0.0}});
  c.push_back({"volume only", {ElasticLaw::skalak(0.0, 0.0), 0.0, BendingReference::RestShape, 2.0}});
  c.push_back({"all terms", {ElasticLaw::skalak(1.0, 2.0), 0.07, BendingReference::Flat, 0.5}});
  return c;
}

}  // namespace

TEST(Capsule, ForcesAreExactGradientOnPerturbedIcosphere) {
  const Mesh m = icosphere(3, kA);
  ASSERT_EQ(m.numFaces(), 1280);
  const auto x = deformed(m);
  for (const auto& c : cases()) {
    const Capsule cap(m, c.params);
    std::vector<Vec3> F(x.size(), Vec3::Zero());
    const auto E = cap.addForces(x, F);
    EXPECT_NEAR(E.total(), cap.energies(x).total(), 1e-12 * E.total());
    auto energy = [&](const std::vector<Vec3>& y) { return cap.energies(y).total(); };
    const double err = relativeError(F, fdForces(energy, x, 1e-5));
    const double fmax = maxNorm(F);
    const double net = netForce(F).norm() / fmax;
    const double torque = netTorque(x, F, Vec3::Zero()).norm() / (kA * fmax);
    std::printf("[capsule FD] %-13s: max rel. error %.2e, |sum F|/max|F| %.1e, |sum x x F|/(a max|F|) %.1e\n",
                c.label, err, net, torque);
    EXPECT_LT(err, 1e-6) << c.label;
    EXPECT_LT(net, 1e-10) << c.label;
    EXPECT_LT(torque, 1e-10) << c.label;
  }
}

// Frame indifference: F(Q x + t) = Q F(x). From the rest shape (rest-angle
// bending) the forces vanish; with the flat bending reference the rest sphere
// is not force-free, and its forces must rotate with it.
TEST(Capsule, NoForceUnderRigidTranslationAndRotation) {
  const Vec3 c(10, 20, 30);
  const Mesh m = icosphere(3, kA, c);
  const auto Q = rotation(2.2, Vec3(1, 0.3, -0.4));
  const Vec3 t(-123.4, 56.7, 8.9);
  for (const auto& cs : cases()) {
    const Capsule cap(m, cs.params);
    // Force scale of a 10 % anisotropic stretch (changes every term), to judge round-off.
    Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
    S(0, 0) = 1.1;
    std::vector<Vec3> Fs(m.vertices.size(), Vec3::Zero());
    cap.addForces(affine(m.vertices, S, c), Fs);
    std::vector<Vec3> F0(m.vertices.size(), Vec3::Zero());
    const auto E0 = cap.addForces(m.vertices, F0);
    const double scale = std::max(maxNorm(Fs), maxNorm(F0));
    std::vector<Vec3> x = affine(m.vertices, Q, c);
    for (auto& v : x) v += t;
    std::vector<Vec3> F(x.size(), Vec3::Zero());
    const auto E = cap.addForces(x, F);
    double dev = 0;
    for (size_t i = 0; i < x.size(); ++i) dev = std::max(dev, (F[i] - Q * F0[i]).norm());
    EXPECT_LT(dev, 1e-10 * scale) << cs.label;
    const double Escale = std::max(E0.total(), cap.energies(affine(m.vertices, S, c)).total());
    EXPECT_NEAR(E.total(), E0.total(), 1e-10 * Escale) << cs.label;
    if (cs.params.bending_reference == BendingReference::RestShape) {
      EXPECT_LT(maxNorm(F), 1e-10 * scale) << cs.label;
      // Not exactly zero: Skalak's w is linear in I1, I2 near rest, so their round-off shows.
      EXPECT_LT(std::abs(E.total()), 1e-12 * Escale) << cs.label;
    }
  }
}

// A vertex of face f moved tangentially just across the opposite edge flips
// f alone (the other faces of its umbrella keep their orientation): the
// invariants cannot see it, the capsule must report f.
TEST(Capsule, InvertedElementIsReportedWithItsIndex) {
  const Mesh m = icosphere(3, kA);
  const Capsule cap(m, {ElasticLaw::skalak(1.0, 2.0), 0.0, BendingReference::RestShape, 0.0});
  EXPECT_TRUE(cap.badElements(m.vertices).empty());
  for (int target : {0, 417, 1279}) {
    auto x = m.vertices;
    const Face& f = m.faces[target];
    const Vec3 mid = 0.5 * (x[f[1]] + x[f[2]]);
    x[f[0]] = mid + 0.15 * (mid - x[f[0]]);
    const auto bad = cap.badElements(x);
    ASSERT_EQ(bad.size(), 1u) << target;
    EXPECT_EQ(bad[0].first, target);
    EXPECT_EQ(bad[0].second, ElementState::Inverted);
    std::vector<Vec3> F(x.size(), Vec3::Zero());
    try {
      cap.addForces(x, F);
      FAIL() << "no exception";
    } catch (const ElementError& e) {
      EXPECT_EQ(e.element(), target);
      EXPECT_EQ(e.state(), ElementState::Inverted);
      EXPECT_NE(std::string(e.what()).find("element " + std::to_string(target) + " is inverted"),
                std::string::npos)
          << e.what();
    }
    EXPECT_EQ(maxNorm(F), 0.0);  // nothing written before the check
  }
  // Inversion is judged against the neighbours, so a capsule turned upside
  // down is not "inverted".
  EXPECT_TRUE(cap.badElements(affine(m.vertices, rotation(3.1, Vec3::UnitX()))).empty());
}

// With Inversion::Count the same flip is counted, not fatal: the forces are
// computed (finite, and those of the flipped shape: the invariants do not see
// the flip) and a degenerate element still fails.
TEST(Capsule, InvertedElementIsCountedWhenAsked) {
  const Mesh m = icosphere(3, kA);
  CapsuleParams p{ElasticLaw::skalak(1.0, 2.0), 0.0, BendingReference::RestShape, 0.0};
  p.inversion = CapsuleParams::Inversion::Count;
  const Capsule cap(m, p);
  std::vector<Vec3> F(m.vertices.size(), Vec3::Zero());
  cap.addForces(m.vertices, F);
  EXPECT_EQ(cap.invertedElements(), 0);
  auto x = m.vertices;
  const Face& f = m.faces[417];
  const Vec3 mid = 0.5 * (x[f[1]] + x[f[2]]);
  x[f[0]] = mid + 0.15 * (mid - x[f[0]]);
  ASSERT_NO_THROW(cap.addForces(x, F));
  EXPECT_EQ(cap.invertedElements(), 1);
  EXPECT_TRUE(std::isfinite(maxNorm(F)));
  EXPECT_GT(maxNorm(F), 0.0);
  // Two flipped faces far apart: two.
  const Face& g = m.faces[3];
  const Vec3 mid2 = 0.5 * (x[g[1]] + x[g[2]]);
  x[g[0]] = mid2 + 0.15 * (mid2 - x[g[0]]);
  ASSERT_EQ(cap.badElements(x).size(), 2u);
  cap.addForces(x, F);
  EXPECT_EQ(cap.invertedElements(), 2);
  // Degenerate: fails as before.
  auto y = m.vertices;
  const Face& d = m.faces[33];
  y[d[0]] = 0.5 * (y[d[1]] + y[d[2]]);
  EXPECT_THROW(cap.addForces(y, F), ElementError);
}

TEST(Capsule, DegenerateElementIsReported) {
  const Mesh m = icosphere(3, kA);
  const Capsule cap(m, {ElasticLaw::neoHookean(1.0), 0.0, BendingReference::RestShape, 0.0});
  auto x = m.vertices;
  const Face& f = m.faces[33];
  x[f[0]] = 0.5 * (x[f[1]] + x[f[2]]);  // collapses face 33 (and stretches its neighbour)
  const auto bad = cap.badElements(x);
  ASSERT_FALSE(bad.empty());
  EXPECT_EQ(bad[0].first, 33);
  EXPECT_EQ(bad[0].second, ElementState::Degenerate);
  std::vector<Vec3> F(x.size(), Vec3::Zero());
  EXPECT_THROW(cap.addForces(x, F), ElementError);
}

TEST(Capsule, AccumulatesDeterministicallyAndReportsDiagnostics) {
  const Mesh m = icosphere(3, kA);
  const auto x = deformed(m);
  const Capsule cap(m, cases().back().params);
  std::vector<Vec3> F(x.size(), Vec3::Zero()), G(x.size(), Vec3::Ones());
  cap.addForces(x, F);
  cap.addForces(x, G);
  // Accumulated, not overwritten (round-off differs: (1 + a) + b vs 1 + (a + b)).
  for (size_t i = 0; i < x.size(); ++i) EXPECT_LT((G[i] - F[i] - Vec3::Ones()).norm(), 1e-13);
  std::vector<Vec3> H(x.size(), Vec3::Zero());
  cap.addForces(x, H);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_EQ(H[i], F[i]);  // bitwise repeatable
  std::vector<Vec3> wrong(3);
  EXPECT_THROW(cap.addForces(x, wrong), std::invalid_argument);

  const auto d0 = cap.diagnostics(m.vertices);
  EXPECT_NEAR(d0.volume, d0.volumeRest, 1e-12 * d0.volume);
  EXPECT_NEAR(d0.area, d0.areaRest, 1e-12 * d0.area);
  EXPECT_NEAR(d0.maxEdgeStretch, 1.0, 1e-14);
  EXPECT_NEAR(d0.energy.elastic, 0.0, 1e-12);
  EXPECT_NEAR(d0.energy.volume, 0.0, 1e-12);
  // This case bends against a flat reference: the rest sphere carries ≈ 1.035 × 8πκb.
  EXPECT_NEAR(d0.energy.bending / (8 * std::numbers::pi * 0.07), 1.035, 5e-3);
  const auto d = cap.diagnostics(x);
  EXPECT_GT(d.maxEdgeStretch, 1.1);
  EXPECT_GT(d.maxI1, 0.1);
  EXPECT_GT(d.energy.elastic, 0.0);
  EXPECT_GT(d.ellipsoid.semiAxes[0], d.ellipsoid.semiAxes[2]);
}

TEST(Capsule, RejectsBadMeshesAndParameters) {
  Mesh open = icosphere(2, 1.0);
  open.faces.pop_back();
  EXPECT_THROW(Capsule(open, {}), std::runtime_error);
  CapsuleParams p;
  p.kappa_b = -1;
  EXPECT_THROW(Capsule(icosphere(2, 1.0), p), std::invalid_argument);
}
