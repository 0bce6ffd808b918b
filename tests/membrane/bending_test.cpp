// Tests of lib/membrane/bending: dihedral sign and robustness, exact forces,
// rest-shape neutrality, and the icosphere energy against the continuum
// Helfrich value 8πκb of a sphere with H0 = 0 (conventions.md; the dihedral
// model is known to give ≈ 1.035 × 8πκb on icospheres, pitfalls.md).
#include "membrane/bending.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "membrane/checks.hpp"

using namespace softpair::membrane;
using namespace softpair::membrane::checks;

namespace {

// A hinge: shared edge a=(0,0,0) -> b=(1,0,0); face A = (a, b, c) flat in the
// xy plane with c at y > 0 (normal +z); face B = (b, a, d) with d rotated
// below the plane by the hinge angle, i.e. a convex ridge for angle > 0.
std::vector<Vec3> hinge(double angle) {
  return {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.4, 1.0, 0.0),
          Vec3(0.6, -std::cos(angle), -std::sin(angle))};
}
const Edge kHinge{0, 1, 0, 1, 2, 3};

}  // namespace

TEST(Dihedral, SignMagnitudeAndNearPi) {
  for (double t : {0.0, 0.3, -0.3, 1.2, -2.0, 3.0, -3.1, 3.14159}) {
    EXPECT_NEAR(dihedralAngle(hinge(t), kHinge), t, 1e-12) << t;
  }
  // Scale and rigid-motion invariance.
  auto x = affine(hinge(0.7), 3.0 * rotation(0.9, Vec3(1, 2, 3)), Vec3(1, 1, 1));
  EXPECT_NEAR(dihedralAngle(x, kHinge), 0.7, 1e-12);
  // The sphere is convex everywhere: all angles positive.
  const Mesh m = icosphere(2, 1.0);
  for (const auto& e : buildEdges(m)) EXPECT_GT(dihedralAngle(m.vertices, e), 0.0);
}

TEST(Dihedral, HingeEnergyAndWrappedRestAngle) {
  const double kb = 0.37;
  EXPECT_NEAR(edgeBendingEnergy(hinge(0.5), kHinge, 0.0, kb), std::numbers::sqrt3 * kb * 0.25, 1e-14);
  EXPECT_NEAR(edgeBendingEnergy(hinge(0.5), kHinge, 0.2, kb), std::numbers::sqrt3 * kb * 0.09, 1e-14);
  // Rest angle near π, current angle just across ±π: Δθ is small, not 2π.
  const double t0 = std::numbers::pi - 0.01;
  const auto x = hinge(-std::numbers::pi + 0.01);
  EXPECT_NEAR(edgeBendingEnergy(x, kHinge, t0, kb), std::numbers::sqrt3 * kb * 0.02 * 0.02, 1e-12);
}

TEST(Bending, HingeForcesAreExactGradient) {
  const double kb = 1.3;
  for (double t : {0.4, -1.0, 2.5}) {
    const auto x = perturbed(hinge(t), 0.05, 7);
    Vec3 f[4];
    edgeBendingForces(x, kHinge, 0.1, kb, f);
    auto E = [&](const std::vector<Vec3>& y) { return edgeBendingEnergy(y, kHinge, 0.1, kb); };
    const auto fd = fdForces(E, x, 1e-6);
    const std::vector<Vec3> F(f, f + 4);
    EXPECT_LT(relativeError(F, fd), 1e-8) << t;
    EXPECT_LT(netForce(F).norm(), 1e-13 * maxNorm(F));
    EXPECT_LT(netTorque(x, F, Vec3::Zero()).norm(), 1e-13 * maxNorm(F));
  }
}

TEST(Bending, PerturbedIcosphereForcesAreExactGradient) {
  const double a = 5.0, kb = 0.8;
  const Mesh m = icosphere(3, a);
  const auto edges = buildEdges(m);
  const double h = meanEdgeLength(m);
  const auto x = perturbed(m.vertices, 0.15 * h, 99);
  for (bool flat : {false, true}) {
    const auto t0 = restAngles(m.vertices, edges, flat);
    std::vector<Vec3> F(x.size(), Vec3::Zero());
    const double E = addBendingForces(x, edges, t0, kb, F);
    EXPECT_NEAR(E, bendingEnergy(x, edges, t0, kb), 1e-12 * E);
    auto energy = [&](const std::vector<Vec3>& y) { return bendingEnergy(y, edges, t0, kb); };
    const auto fd = fdForces(energy, x, 1e-6 * a);
    const double err = relativeError(F, fd);
    std::printf("[bending FD] 1280 faces, %s reference: max rel. error %.2e\n", flat ? "flat" : "rest", err);
    EXPECT_LT(err, 1e-6);
    const double fmax = maxNorm(F);
    EXPECT_LT(netForce(F).norm(), 1e-10 * fmax);
    EXPECT_LT(netTorque(x, F, Vec3::Zero()).norm() / a, 1e-10 * fmax);
  }
}

TEST(Bending, RestShapeIsBendingFreeAlsoAfterRigidMotion) {
  const Mesh m = icosphere(3, 4.0, Vec3(2, 3, 4));
  const auto edges = buildEdges(m);
  const auto t0 = restAngles(m.vertices, edges);
  std::vector<Vec3> F(m.vertices.size(), Vec3::Zero());
  EXPECT_EQ(addBendingForces(m.vertices, edges, t0, 1.0, F), 0.0);
  EXPECT_EQ(maxNorm(F), 0.0);
  const auto x = affine(m.vertices, rotation(2.0, Vec3(1, -1, 0.5)), Vec3(2, 3, 4));
  std::vector<Vec3> G(x.size(), Vec3::Zero());
  const double E = addBendingForces(x, edges, t0, 1.0, G);
  EXPECT_LT(E, 1e-24);
  EXPECT_LT(maxNorm(G), 1e-12);
}

// √3 κb Σθ² on icospheres with θ0 = 0 vs 8πκb: within 4 % and ≈ 1.035
// (pitfalls.md); independent of the radius (the energy is scale invariant).
TEST(Bending, IcosphereEnergyNear8PiKappaB) {
  const double kb = 2.0, target = 8 * std::numbers::pi * kb;
  double prev = 0;
  for (int k : {3, 4, 5}) {
    const Mesh m = icosphere(k, 3.0 + k);
    const auto edges = buildEdges(m);
    const auto t0 = restAngles(m.vertices, edges, /*flat=*/true);
    const double E = bendingEnergy(m.vertices, edges, t0, kb);
    std::printf("[bending] icosphere %5d faces: E/(8 pi kb) = %.5f\n", m.numFaces(), E / target);
    EXPECT_LT(std::abs(E / target - 1), 0.04) << m.numFaces();
    EXPECT_NEAR(E / target, 1.035, 0.005) << m.numFaces();
    if (prev > 0) {
      EXPECT_NEAR(E / target, prev, 2e-3);  // flat with refinement
    }
    prev = E / target;
  }
}

// The energy-only Jülicher discretisation converges to 8πκb on icospheres,
// unlike the dihedral model (which stays at ≈ 1.035 × 8πκb).
TEST(Bending, JulicherEnergyConvergesTo8PiKappaB) {
  const double kb = 0.5, target = 8 * std::numbers::pi * kb;
  double prevErr = 1;
  for (int k : {2, 3, 4, 5}) {
    const Mesh m = icosphere(k, 2.0);
    const double E = julicherBendingEnergy(m.vertices, m.faces, buildEdges(m), kb);
    const double err = std::abs(E / target - 1);
    std::printf("[bending] Juelicher, icosphere %5d faces: E/(8 pi kb) = %.5f\n", m.numFaces(), E / target);
    EXPECT_LT(err, 0.5 * prevErr) << m.numFaces();
    prevErr = err;
  }
  EXPECT_LT(prevErr, 2e-3);
}
