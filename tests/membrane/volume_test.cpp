// Tests of lib/membrane/volume: face-integral volume, area, centroid and
// inertia (exact on a cube, converging on icospheres), equivalent-ellipsoid
// semi-axes and Taylor deformation of stretched spheres, the volume penalty.
#include "membrane/volume.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "membrane/checks.hpp"

using namespace softpair::membrane;
using namespace softpair::membrane::checks;

namespace {

// Axis-aligned box [0,sx]×[0,sy]×[0,sz] as 12 outward triangles.
Mesh box(double sx, double sy, double sz, const Vec3& o) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(o + Vec3((i & 1) * sx, ((i >> 1) & 1) * sy, ((i >> 2) & 1) * sz));
  // Quads (counter-clockwise seen from outside), split in two.
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    m.faces.push_back({f[0], f[1], f[2]});
    m.faces.push_back({f[0], f[2], f[3]});
  }
  return m;
}

}  // namespace

TEST(Volume, BoxIsExact) {
  const double sx = 2, sy = 3, sz = 5;
  const Vec3 o(100, -50, 7);
  const Mesh m = box(sx, sy, sz, o);
  ASSERT_NO_THROW(checkClosedOriented(m));
  const auto vm = volumeMoments(m.vertices, m.faces);
  EXPECT_NEAR(vm.volume, sx * sy * sz, 1e-12);
  EXPECT_NEAR(surfaceArea(m.vertices, m.faces), 2 * (sx * sy + sy * sz + sx * sz), 1e-12);
  EXPECT_LT((vm.centroid - (o + Vec3(sx, sy, sz) / 2)).norm(), 1e-12);
  // Unit density: I_xx = V (sy² + sz²)/12, off-diagonals 0.
  const double V = sx * sy * sz;
  EXPECT_NEAR(vm.inertia(0, 0), V * (sy * sy + sz * sz) / 12, 1e-10);
  EXPECT_NEAR(vm.inertia(1, 1), V * (sx * sx + sz * sz) / 12, 1e-10);
  EXPECT_NEAR(vm.inertia(2, 2), V * (sx * sx + sy * sy) / 12, 1e-10);
  EXPECT_NEAR(vm.inertia(0, 1), 0.0, 1e-10);
  EXPECT_NEAR(vm.inertia(1, 2), 0.0, 1e-10);
  EXPECT_NEAR(vm.inertia(0, 2), 0.0, 1e-10);
}

TEST(Volume, IcosphereConvergesToSphere) {
  const double a = 3.0;
  const Vec3 c(1e4, -2e3, 5.0);  // far from the origin: unwrapped periodic coordinates
  const double V = 4.0 / 3.0 * std::numbers::pi * a * a * a, A = 4 * std::numbers::pi * a * a;
  double prevV = 1, prevA = 1, prevI = 1;
  for (int k = 2; k <= 5; ++k) {
    const Mesh m = icosphere(k, a, c);
    const auto vm = volumeMoments(m.vertices, m.faces);
    const double eV = 1 - vm.volume / V, eA = 1 - surfaceArea(m.vertices, m.faces) / A;
    const double I0 = 0.4 * V * a * a;  // (2/5) M a², M = V
    const double eI = 1 - vm.inertia(0, 0) / I0;
    std::printf("[volume] icosphere %5d faces: 1-V/V_sphere %.2e, 1-A/A_sphere %.2e, 1-Ixx/I_sphere %.2e\n",
                m.numFaces(), eV, eA, eI);
    EXPECT_GT(eV, 0);  // inscribed polyhedron
    EXPECT_LT(eV, 0.3 * prevV);  // second order: each refinement ~ /4
    EXPECT_LT(eA, 0.3 * prevA);
    EXPECT_LT(std::abs(eI), 0.3 * prevI);
    EXPECT_LT((vm.centroid - c).norm(), 1e-9 * a);
    EXPECT_NEAR(vm.inertia(0, 0), vm.inertia(1, 1), 1e-3 * I0);
    EXPECT_NEAR(vm.inertia(0, 1), 0.0, 1e-9 * I0);
    prevV = eV, prevA = eA, prevI = std::abs(eI);
  }
  EXPECT_LT(prevV, 1e-3);
}

// Sphere stretched by (sx, sy, sz): an ellipsoid with semi-axes a·s, so
// D = (L - B)/(L + B) in the x-z plane is (sx - sz)/(sx + sz); then rotated
// about y by φ, the inclination from x towards z is φ. The icosphere's second
// moment is isotropic (icosahedral symmetry), and an affine map transforms it
// as A S Aᵀ, so D and the axis ratios come out exact to round-off at every
// resolution; only the lengths carry the inscribed-polyhedron error.
TEST(Volume, EllipsoidAxesTaylorDeformationAndInclination) {
  const double a = 2.0;
  const Vec3 s(1.5, 1.0, 0.7);
  const double Dexact = (s.x() - s.z()) / (s.x() + s.z());
  double prevErr = 1;
  for (int k : {3, 4, 5}) {
    const Mesh m = icosphere(k, a);
    const auto x = affine(m.vertices, s.asDiagonal().toDenseMatrix());
    const auto vm = volumeMoments(x, m.faces);
    const auto el = equivalentEllipsoid(vm);
    EXPECT_NEAR(el.semiAxes[0] / (a * s.x()), 1.0, 1.5e-2);
    EXPECT_NEAR(el.semiAxes[1] / (a * s.y()), 1.0, 1.5e-2);
    EXPECT_NEAR(el.semiAxes[2] / (a * s.z()), 1.0, 1.5e-2);
    const auto t = taylorDeformation(vm, Vec3::UnitX(), Vec3::UnitZ());
    const double errL = std::abs(t.L / (a * s.x()) - 1);
    std::printf("[taylor] %5d faces: D = %.6f (exact %.6f), L/(a sx) = %.5f\n", m.numFaces(), t.D, Dexact,
                t.L / (a * s.x()));
    EXPECT_NEAR(t.D, Dexact, 1e-12);
    EXPECT_NEAR(t.B / t.L, s.z() / s.x(), 1e-12);
    EXPECT_LT(errL, 0.3 * prevErr);  // lengths converge at second order
    prevErr = errL;
    EXPECT_NEAR(t.inclination, 0.0, 1e-8);
    for (double phi : {0.3, -0.6, 1.2}) {
      // Rotation by φ about -y turns +x towards +z.
      const auto xr = affine(x, rotation(phi, -Vec3::UnitY()));
      const auto tr = taylorDeformation(volumeMoments(xr, m.faces), Vec3::UnitX(), Vec3::UnitZ());
      EXPECT_NEAR(tr.inclination, phi, 1e-8) << phi;
      EXPECT_NEAR(tr.D, t.D, 1e-10);
    }
  }
}

// The trace of an icosphere-meshed ellipsoid in the x-z plane gives the exact
// (L - B)/(L + B) up to the polyhedral approximation, and the inclination
// follows a rotation about y.
TEST(Volume, ProfileTaylorDeformationOfAnEllipsoid) {
  const double a = 2.0;
  const Vec3 s(1.5, 1.0, 0.7);
  const double Dexact = (s.x() - s.z()) / (s.x() + s.z());
  for (int k : {3, 4, 5}) {
    const Mesh m = icosphere(k, a);
    const auto x = affine(m.vertices, s.asDiagonal().toDenseMatrix());
    // Unrotated, the icosphere has vertices on the axes: L and B are exact.
    const auto t = profileDeformation(x, m.faces, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ());
    EXPECT_NEAR(t.D, Dexact, 1e-12);
    EXPECT_NEAR(t.inclination, 0.0, 1e-12);
    // The sphere's mesh turned before the stretch, then the ellipsoid turned
    // back and on by 0.4 rad about -y: the extremes now fall between vertices.
    const auto xs = affine(affine(m.vertices, rotation(0.3, Vec3(1, 2, 3).normalized())), s.asDiagonal().toDenseMatrix());
    const auto tr = profileDeformation(affine(xs, rotation(0.4, -Vec3::UnitY())), m.faces, Vec3::Zero(), Vec3::UnitX(),
                                       Vec3::UnitZ());
    const double err = std::abs(tr.D - Dexact);
    std::printf("[profile] %5d faces, rotated: D = %.6f (exact %.6f), inclination %.4f\n", m.numFaces(), tr.D, Dexact,
                tr.inclination);
    // The trace points lie on chords and are sampled at edge crossings: both
    // errors are below 1e-3 of D from 1280 faces on (measured 2-6e-4), but not
    // monotone in the refinement (where the extremes fall between crossings).
    EXPECT_LT(err, 1e-3 * Dexact);
    EXPECT_NEAR(tr.inclination, 0.4, 0.01);
  }
  const Mesh m = icosphere(3, a);
  EXPECT_THROW(profileDeformation(m.vertices, m.faces, Vec3(0, 10, 0), Vec3::UnitX(), Vec3::UnitZ()), std::runtime_error);
}

TEST(VolumePenalty, ForcesAreExactGradientAndBalanced) {
  const double a = 5.0, kv = 3.0;
  const Mesh m = icosphere(3, a);
  const double V0 = enclosedVolume(m.vertices, m.faces);
  auto x = affine(perturbed(m.vertices, 0.1, 5), 1.08 * Eigen::Matrix3d::Identity());
  std::vector<Vec3> F(x.size(), Vec3::Zero());
  const double E = addVolumePenaltyForces(x, m.faces, V0, kv, F);
  const double dV = enclosedVolume(x, m.faces) - V0;
  EXPECT_NEAR(E, kv * dV * dV / (2 * V0), 1e-12 * E);
  EXPECT_NEAR(E, volumePenaltyEnergy(x, m.faces, V0, kv), 1e-12 * E);
  // V is linear in each single coordinate, so E is quadratic in it and the
  // central difference is exact for any step: a large step limits round-off.
  auto energy = [&](const std::vector<Vec3>& y) { return volumePenaltyEnergy(y, m.faces, V0, kv); };
  const double err = relativeError(F, fdForces(energy, x, 1e-3 * a));
  std::printf("[volume penalty FD] 1280 faces: max rel. error %.2e\n", err);
  EXPECT_LT(err, 1e-6);
  const double fmax = maxNorm(F);
  EXPECT_LT(netForce(F).norm(), 1e-10 * fmax);
  EXPECT_LT(netTorque(x, F, Vec3::Zero()).norm() / a, 1e-10 * fmax);
  // Inflated capsule: the penalty pulls inward.
  for (size_t i = 0; i < x.size(); ++i) EXPECT_LT(F[i].dot(x[i]), 0.0);
  // At V = V0 no force.
  std::vector<Vec3> G(m.vertices.size(), Vec3::Zero());
  EXPECT_EQ(addVolumePenaltyForces(m.vertices, m.faces, V0, kv, G), 0.0);
  EXPECT_EQ(maxNorm(G), 0.0);
}

TEST(Volume, InwardMeshIsRejected) {
  Mesh m = icosphere(1, 1.0);
  for (auto& f : m.faces) std::swap(f[1], f[2]);
  EXPECT_LT(enclosedVolume(m.vertices, m.faces), 0);
  EXPECT_THROW(volumeMoments(m.vertices, m.faces), std::runtime_error);
}
