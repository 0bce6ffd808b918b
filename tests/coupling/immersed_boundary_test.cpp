// Interpolation and spreading (lib/coupling/immersed_boundary.hpp).
#include "coupling/immersed_boundary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

using namespace softpair;
using namespace softpair::coupling;

namespace {

std::vector<Vec3> somePoints(double shift) {
  std::vector<Vec3> p;
  for (int k = 0; k < 40; ++k)
    p.push_back({3.3 + 0.37 * k + shift, 4.1 + std::sin(0.7 * k) * 2.2, 5.05 + std::cos(1.3 * k) * 1.9});
  return p;
}

// Periodic in x and y, walls in z moving at the given velocities.
boundary::Box zWalls(long nx, long ny, long nz, Vec3 low = {0, 0, 0}, Vec3 high = {0, 0, 0}) {
  boundary::Box box = boundary::periodicBox(nx, ny, nz);
  box.setWalls(2, low, high);
  return box;
}

std::unique_ptr<lattice::Fluid> withForceField(const boundary::Box& box) {
  lattice::FluidParams fp;
  fp.force_field = true;
  return lattice::Fluid::create(box, fp);
}

class PerKernel : public ::testing::TestWithParam<Kernel> {};

TEST_P(PerKernel, SpreadsTheTotalForceExactly) {
  // Periodic in x and y (points straddle the x boundary), walls in z far away.
  const boundary::Box box = zWalls(12, 10, 12);
  auto fluid = withForceField(box);
  ImmersedBoundary ib(box, GetParam());
  auto pts = somePoints(-4.0);  // x from -0.7 to 13.7: across both periodic ends
  std::vector<Vec3> F;
  Vec3 total{0, 0, 0};
  for (std::size_t k = 0; k < pts.size(); ++k) {
    F.push_back({1e-3 * std::sin(1.0 * k), -2e-3 + 1e-4 * k, 5e-4 * std::cos(2.0 * k)});
    for (int d = 0; d < 3; ++d) total[d] += F.back()[d];
  }
  fluid->initialise([](long, long, long, double& rho, Vec3& u) { rho = 1; u = {0, 0, 0}; });
  const Vec3 dropped = ib.spread(*fluid, pts, F);
  EXPECT_EQ(dropped[0], 0.0);
  // Read the field back through the velocity: u = F/(2 rho) at rest.
  Vec3 sum{0, 0, 0};
  for (long z = 0; z < 12; ++z)
    for (long y = 0; y < 10; ++y)
      for (long x = 0; x < 12; ++x) {
        const auto u = fluid->velocity(x, y, z);
        for (int d = 0; d < 3; ++d) sum[d] += 2 * u[d];
      }
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(sum[d], total[d], 1e-15);
}

TEST_P(PerKernel, InterpolatesLinearFieldsExactly) {
  boundary::Box box = boundary::periodicBox(24, 14, 12);  // wide enough that no stencil wraps
  auto fluid = lattice::Fluid::create(box, lattice::FluidParams{});
  auto field = [](double x, double y, double z) {
    return Vec3{0.01 + 1e-3 * y - 5e-4 * z, -2e-3 + 4e-4 * x, 3e-4 * x + 2e-4 * y + 1e-4 * z};
  };
  fluid->initialise([&](long x, long y, long z, double& rho, Vec3& u) {
    rho = 1;
    u = field(x, y, z);
  });
  ImmersedBoundary ib(box, GetParam());
  const auto pts = somePoints(0.0);  // interior: stencils do not wrap
  std::vector<Vec3> U;
  ib.interpolate(*fluid, pts, U);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Vec3 e = field(pts[k][0], pts[k][1], pts[k][2]);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(U[k][d], e[d], 1e-15) << name(GetParam()) << " point " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(All, PerKernel, ::testing::Values(Kernel::TwoPoint, Kernel::ThreePoint, Kernel::FourPoint));

// Positions may be unwrapped by many periods (a capsule that has travelled
// along a periodic duct): indices wrap into the domain, weights are those of
// the wrapped position (exact here: offsets by whole periods are exact).
TEST(AxisStencil, WrapsUnwrappedPeriodicPositions) {
  const long n = 12;
  for (double p : {3.25, 0.375, 11.625, -0.3125}) {  // dyadic: p + k n is exact
    const AxisStencil home = axisStencil(Kernel::FourPoint, p, n, true);
    for (long periods : {-1000L, -2L, -1L, 1L, 3L, 1001L}) {
      const AxisStencil s = axisStencil(Kernel::FourPoint, p + double(periods * n), n, true);
      ASSERT_EQ(s.count, home.count);
      for (int i = 0; i < s.count; ++i) {
        EXPECT_EQ(s.raw[i], home.raw[i] + periods * n);
        EXPECT_EQ(s.index[i], ((home.raw[i] % n) + n) % n) << "p " << p << " periods " << periods;
        EXPECT_GE(s.index[i], 0);
        EXPECT_LT(s.index[i], n);
        EXPECT_EQ(s.weight[i], home.weight[i]);
        EXPECT_EQ(s.beyond_wall[i], 0);
      }
    }
  }
  // On a wall axis nothing wraps: nodes outside [0, n) are beyond a wall.
  const AxisStencil w = axisStencil(Kernel::ThreePoint, 0.2, n, false);
  ASSERT_EQ(w.count, 3);
  EXPECT_EQ(w.raw[0], -1);
  EXPECT_EQ(w.beyond_wall[0], -1);
  EXPECT_EQ(w.beyond_wall[1], 0);
}

// The time step computes the stencils once (spread at X(t)) and interpolates
// from them after the fluid step: the same bits as from the points, across the
// periodic ends and next to a wall.
TEST(ImmersedBoundary, SharedStencilsGiveTheSameBitsAsPoints) {
  const boundary::Box box = zWalls(12, 10, 12, {0, 0, 0}, {0.01, 0, 0});
  auto fluid = withForceField(box);
  fluid->initialise([](long x, long y, long z, double& rho, Vec3& u) {
    rho = 1 + 1e-3 * std::sin(0.5 * x);
    u = {1e-3 * std::cos(0.3 * y + 0.2 * z), 2e-4 * x, -1e-4 * z};
  });
  ImmersedBoundary ib(box, Kernel::ThreePoint);
  auto pts = somePoints(-4.0);  // across both periodic x ends
  pts.push_back({5.0, 5.0, 11.3});  // stencil reaches beyond the high wall
  std::vector<Vec3> F;
  for (std::size_t k = 0; k < pts.size(); ++k) F.push_back({1e-3 * std::sin(1.0 * k), 2e-4, -3e-4 * std::cos(2.0 * k)});
  Stencils st;
  ib.stencils(pts, st);
  ASSERT_EQ(st.size(), pts.size());
  EXPECT_TRUE(st.back().near_face);
  EXPECT_FALSE(st.front().near_face);
  std::vector<Vec3> b1, b2;
  Vec3 d1{0, 0, 0}, d2{0, 0, 0};
  const NodeBox n1 = ib.spreadToBuffer(pts, F, b1, d1), n2 = ib.spreadToBuffer(st, F, b2, d2);
  EXPECT_EQ(n1.lo, n2.lo);
  EXPECT_EQ(n1.size, n2.size);
  ASSERT_EQ(b1.size(), b2.size());
  EXPECT_EQ(0, std::memcmp(b1.data(), b2.data(), b1.size() * sizeof(Vec3)));
  EXPECT_EQ(d1, d2);
  EXPECT_NE(d1[0], 0.0);
  fluid->addForceBox(n1.lo, n1.size, b1);
  fluid->step();
  std::vector<Vec3> U1, U2;
  ImmersedBoundary::Scratch scratch;
  ib.interpolate(*fluid, pts, U1);
  ib.interpolate(*fluid, st, U2, scratch);
  ASSERT_EQ(U1.size(), U2.size());
  EXPECT_EQ(0, std::memcmp(U1.data(), U2.data(), U1.size() * sizeof(Vec3)));
}

TEST(ImmersedBoundary, NextToAWallUsesWallVelocityAndReportsDroppedForce) {
  const boundary::Box box = zWalls(8, 8, 8, {0.02, 0, 0});
  auto fluid = withForceField(box);
  fluid->initialise([](long, long, long, double& rho, Vec3& u) { rho = 1; u = {0, 0, 0}; });
  ImmersedBoundary ib(box, Kernel::ThreePoint);
  std::vector<Vec3> U;
  ib.interpolate(*fluid, {{4.0, 4.0, -0.2}}, U);  // stencil nodes z = -1 (beyond wall), 0, 1
  EXPECT_NEAR(U[0][0], 0.02 * phi3(-1 + 0.2), 1e-15);
  const Vec3 dropped = ib.spread(*fluid, {{4.0, 4.0, -0.2}}, {{1.0, 0, 0}});
  EXPECT_NEAR(dropped[0], phi3(-1 + 0.2), 1e-15);
}

// A symmetry face (the half box, issue 14): points mirrored about the plane
// y = 5.5 of a full duct (12 nodes across y) against the half y >= 6 with
// the plane at its low face. Spreading from every point (the meshes stay
// whole) and dropping what lands beyond the plane gives each real node its
// full-box force; interpolation beyond the plane reads the mirror node with
// the normal component negated, so a mirrored pair of points gets mirrored
// velocities. For each kernel: FP64 round-off.
TEST_P(PerKernel, HalfBoxWithSymmetryFaceEqualsFullBox) {
  boundary::Box full = boundary::ductBox(9, 12, 10);
  boundary::Box half = full;
  half.nodes[1] = 6;
  half.setFace(1, boundary::Low, boundary::FaceKind::Symmetry);
  const double plane = 5.5;
  std::vector<Vec3> pts_full, F_full, pts_half, F_half;
  for (int k = 0; k < 30; ++k) {
    const double d = 0.05 + 0.13 * k;  // from the plane, into the real half; some stencils cross it
    const Vec3 p{1.0 + 0.27 * k, plane + d, 4.6 + 1.8 * std::sin(0.9 * k)};
    const Vec3 f{1e-3 * std::sin(1.0 * k), 2e-3 * std::cos(0.4 * k), -5e-4};
    for (int s = 1; s >= -1; s -= 2) {  // the point and its mirror twin
      pts_full.push_back({p[0], plane + s * d, p[2]});
      F_full.push_back({f[0], s * f[1], f[2]});
      pts_half.push_back({p[0], -0.5 + s * d, p[2]});
      F_half.push_back(F_full.back());
    }
  }
  auto a = withForceField(full), b = withForceField(half);
  a->initialise([](long, long, long, double& rho, Vec3& u) { rho = 1; u = {0, 0, 0}; });
  b->initialise([](long, long, long, double& rho, Vec3& u) { rho = 1; u = {0, 0, 0}; });
  ImmersedBoundary ia(full, GetParam()), ib(half, GetParam());
  const Vec3 da = ia.spread(*a, pts_full, F_full), db = ib.spread(*b, pts_half, F_half);
  EXPECT_EQ(da, (Vec3{0, 0, 0}));
  EXPECT_EQ(db, (Vec3{0, 0, 0}));  // nothing beyond the plane counts as dropped
  double largest = 0;
  for (long z = 0; z < 10; ++z)
    for (long y = 0; y < 6; ++y)
      for (long x = 0; x < 9; ++x) {
        const auto ua = a->velocity(x, y + 6, z), ub = b->velocity(x, y, z);  // u = F/2 at rest
        for (int d = 0; d < 3; ++d) {
          EXPECT_NEAR(ub[d], ua[d], 1e-18) << x << " " << y << " " << z << " axis " << d;
          largest = std::max(largest, std::fabs(ua[d]));
        }
      }
  EXPECT_GT(largest, 1e-5);  // the points did spread something near the plane
  // A mirror-symmetric flow, then the interpolated velocities: the real
  // point equal in both boxes, its twin mirrored (u_y negated).
  auto flow = [&](double x, double r, double z, double& rho, Vec3& u) {
    rho = 1 + 1e-3 * std::cos(0.4 * x) * std::cos(0.6 * r);
    u = {1e-2 * std::cos(0.3 * r * r + 0.2 * z), 3e-3 * std::sin(0.8 * r) * std::cos(x), -2e-3 * std::cos(z + r * r)};
  };
  a->initialise([&](long x, long y, long z, double& rho, Vec3& u) { flow(x, y - plane, z, rho, u); });
  b->initialise([&](long x, long y, long z, double& rho, Vec3& u) { flow(x, y + 0.5, z, rho, u); });
  std::vector<Vec3> Ua, Ub;
  ia.interpolate(*a, pts_full, Ua);
  ib.interpolate(*b, pts_half, Ub);
  for (std::size_t p = 0; p < pts_full.size(); ++p)
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(Ub[p][d], Ua[p][d], 1e-15) << "point " << p << " axis " << d;
  for (std::size_t p = 0; p < pts_full.size(); p += 2) {
    EXPECT_NEAR(Ub[p + 1][1], -Ub[p][1], 1e-15);
    EXPECT_NEAR(Ub[p + 1][0], Ub[p][0], 1e-15);
  }
}

// A mirrored mesh spreads its kept half only (run/capsule_flow, mirror_meshes):
// each kept point off the plane folds its shares beyond the plane onto the
// image nodes, mirrored; a point on the plane is its own twin and does not.
// The field equals the whole mesh's spread (every point, shares beyond the
// plane dropped) to FP64 round-off, for each kernel.
TEST_P(PerKernel, FoldedSpreadOfTheKeptHalfEqualsTheWholeMesh) {
  boundary::Box half = boundary::ductBox(9, 6, 10);
  half.setFace(1, boundary::Low, boundary::FaceKind::Symmetry);
  std::vector<Vec3> pts_all, F_all, pts_kept, F_kept;
  std::vector<char> fold;
  for (int k = 0; k < 30; ++k) {
    const double d = k % 5 == 0 ? 0.0 : 0.05 + 0.13 * k;  // some on the plane
    const Vec3 p{1.0 + 0.27 * k, -0.5 + d, 4.6 + 1.8 * std::sin(0.9 * k)};
    const Vec3 f{1e-3 * std::sin(1.0 * k), d == 0 ? 0.0 : 2e-3 * std::cos(0.4 * k), -5e-4};
    pts_kept.push_back(p);
    F_kept.push_back(f);
    fold.push_back(d > 0);
    pts_all.push_back(p);
    F_all.push_back(f);
    if (d > 0) {
      pts_all.push_back({p[0], -0.5 - d, p[2]});
      F_all.push_back({f[0], -f[1], f[2]});
    }
  }
  auto a = withForceField(half), b = withForceField(half);
  for (auto* fl : {a.get(), b.get()}) fl->initialise([](long, long, long, double& rho, Vec3& u) { rho = 1; u = {0, 0, 0}; });
  ImmersedBoundary ib(half, GetParam());
  Stencils sa, sb;
  ib.stencils(pts_all, sa);
  ib.stencils(pts_kept, sb);
  std::vector<Vec3> buf_a, buf_b;
  Vec3 da{0, 0, 0}, db{0, 0, 0};
  const NodeBox na = ib.spreadToBuffer(sa, F_all, buf_a, da);
  const NodeBox nb = ib.spreadToBuffer(sb, F_kept, buf_b, db, &fold);
  a->addForceBox(na.lo, na.size, buf_a);
  b->addForceBox(nb.lo, nb.size, buf_b);
  double largest = 0;
  for (long z = 0; z < 10; ++z)
    for (long y = 0; y < 6; ++y)
      for (long x = 0; x < 9; ++x) {
        const auto ua = a->velocity(x, y, z), ub = b->velocity(x, y, z);  // u = F/2 at rest
        for (int d = 0; d < 3; ++d) {
          EXPECT_NEAR(ub[d], ua[d], 1e-18) << x << " " << y << " " << z << " axis " << d;
          largest = std::max(largest, std::fabs(ua[d]));
        }
      }
  EXPECT_GT(largest, 1e-5);
  std::vector<char> wrong(fold.size() + 1, 0);
  EXPECT_THROW(ib.spreadToBuffer(sb, F_kept, buf_b, db, &wrong), std::invalid_argument);
}

TEST(ImmersedBoundary, SymmetryFaceNarrowerThanTheKernelIsRefused) {
  EXPECT_THROW(axisStencil(Kernel::FourPoint, -1.2, 1, boundary::FaceKind::Symmetry, boundary::FaceKind::BounceBack),
               std::runtime_error);
  const AxisStencil s = axisStencil(Kernel::ThreePoint, -0.3, 6, boundary::FaceKind::Symmetry, boundary::FaceKind::BounceBack);
  ASSERT_EQ(s.count, 3);  // nodes -1 (the image of 0), 0, 1
  EXPECT_EQ(s.mirror[0], -1);
  EXPECT_EQ(s.index[0], 0);
  EXPECT_EQ(s.beyond_wall[0], 0);
  EXPECT_EQ(s.boxIndex(0), 0);
}

// The 3-point stencil's weights come from one root (immersed_boundary.cpp);
// they must be phi3 itself, to round-off, wherever the point lies in a cell
// (half-integers included, where an outer weight vanishes).
TEST(ImmersedBoundary, ThreePointStencilIsPhi3) {
  for (int k = 0; k <= 400; ++k) {
    const double x = 3.0 + k / 200.0;  // two cells, in steps of 1/200
    const AxisStencil s = axisStencil(Kernel::ThreePoint, x, 20, true);
    double sum = 0, moment = 0;
    for (int n = 0; n < s.count; ++n) {
      EXPECT_NEAR(s.weight[n], phi3(double(s.raw[n]) - x), 4e-16) << x;
      EXPECT_GT(s.weight[n], 0.0);
      sum += s.weight[n];
      moment += s.weight[n] * (double(s.raw[n]) - x);
    }
    EXPECT_NEAR(sum, 1.0, 1e-15);
    EXPECT_NEAR(moment, 0.0, 1e-15);
    EXPECT_EQ(s.count, (k % 200 == 100) ? 2 : 3) << x;  // at x + 1/2 the far node's weight is 0
  }
}

}  // namespace

namespace softpair::coupling {
namespace {

// Positions one ulp from a half-integer or integer where position - R and
// position + R fall in different binades (7.5 - 1 ulp: 6 - 1 ulp is exact,
// 9 - 1 ulp rounds to 9) once gave 2R + 1 nodes: the 3-point stencil then read
// a weight past its three, the 4-point one wrote past its arrays (a capsule
// "moved 80 lattice spacings in one step", now and then). Every such stencil
// has at most 2R nodes, each within R of the point, weights summing to 1.
TEST(AxisStencil, PositionsNextToBinadeEdgesGiveAtMostTwoRNodes) {
  for (Kernel k : {Kernel::TwoPoint, Kernel::ThreePoint, Kernel::FourPoint}) {
    const double R = supportRadius(k);
    for (int m = -8; m <= 80; ++m)
      for (double c : {double(m), m + 0.5})
        for (double x : {std::nextafter(c, -1e9), c, std::nextafter(c, 1e9)}) {
          const AxisStencil s = axisStencil(k, x, 128, true);
          ASSERT_LE(s.count, int(2 * R)) << "kernel R " << R << " at " << x;
          double sum = 0;
          for (int n = 0; n < s.count; ++n) {
            EXPECT_LT(std::fabs(double(s.raw[n]) - x), R + 1e-12) << x;
            sum += s.weight[n];
          }
          EXPECT_NEAR(sum, 1.0, 1e-14) << "kernel R " << R << " at " << x;
        }
  }
}

}  // namespace
}  // namespace softpair::coupling
