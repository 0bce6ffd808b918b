// Unit tests of the per-node collision kernels (lib/lattice/collision.hpp).
#include "lattice/collision.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace softpair::lattice;

namespace {

template <class R>
void randomState(R* g, unsigned seed) {
  unsigned s = seed;
  for (int i = 0; i < Q; ++i) {
    s = s * 1664525u + 1013904223u;
    g[i] = R(w[i] * (0.05 * ((s >> 8) / double(1 << 24) - 0.5)));
  }
}

template <class R>
void expectConservation(bool trt) {
  R g[Q];
  randomState(g, 7);
  const R F[3] = {R(1e-3), R(-2e-3), R(5e-4)};
  const auto before = moments(g, R(0), R(0), R(0));  // bare moments: rho, j
  if (trt) collideTRT(g, F[0], F[1], F[2], R(1 / 0.8), R(trtOmegaMinus(0.8, 3.0 / 16)));
  else collideBGK(g, F[0], F[1], F[2], R(1 / 0.8));
  const auto after = moments(g, R(0), R(0), R(0));
  const double tol = sizeof(R) == 8 ? 1e-15 : 1e-7;
  EXPECT_NEAR(after.rho, before.rho, tol);  // collision conserves mass
  // Guo forcing adds exactly F to the momentum in one collision.
  EXPECT_NEAR(after.ux * after.rho, before.ux * before.rho + F[0], tol);
  EXPECT_NEAR(after.uy * after.rho, before.uy * before.rho + F[1], tol);
  EXPECT_NEAR(after.uz * after.rho, before.uz * before.rho + F[2], tol);
}

}  // namespace

TEST(Collision, BgkConservesMassAndAddsForceFP64) { expectConservation<double>(false); }
TEST(Collision, TrtConservesMassAndAddsForceFP64) { expectConservation<double>(true); }
TEST(Collision, BgkConservesMassAndAddsForceFP32) { expectConservation<float>(false); }
TEST(Collision, TrtConservesMassAndAddsForceFP32) { expectConservation<float>(true); }

TEST(Collision, EquilibriumIsFixedPoint) {
  double g[Q], h[Q];
  for (int i = 0; i < Q; ++i) g[i] = h[i] = equilibriumShifted<double>(i, 1.01, 0.02, -0.01, 0.03);
  collideBGK(g, 0.0, 0.0, 0.0, 1.3);
  collideTRT(h, 0.0, 0.0, 0.0, 1.3, 0.7);
  for (int i = 0; i < Q; ++i) {
    EXPECT_NEAR(g[i], equilibriumShifted<double>(i, 1.01, 0.02, -0.01, 0.03), 1e-16);
    EXPECT_NEAR(h[i], equilibriumShifted<double>(i, 1.01, 0.02, -0.01, 0.03), 1e-16);
  }
}

TEST(Collision, TrtWithEqualRatesIsBgk) {
  double g[Q], h[Q];
  randomState(g, 11);
  for (int i = 0; i < Q; ++i) h[i] = g[i];
  collideBGK(g, 1e-4, 2e-4, -3e-4, 1.25);
  collideTRT(h, 1e-4, 2e-4, -3e-4, 1.25, 1.25);
  for (int i = 0; i < Q; ++i) EXPECT_NEAR(g[i], h[i], 1e-17);
}

TEST(Collision, MagicParameterDefinesOmegaMinus) {
  const double tau = 0.9, magic = 3.0 / 16;
  const double om = trtOmegaMinus(tau, magic);
  EXPECT_NEAR((tau - 0.5) * (1 / om - 0.5), magic, 1e-15);
}

TEST(Collision, MomentsIncludeHalfForce) {
  double g[Q] = {};
  const auto m = moments(g, 2e-3, 0.0, -4e-3);
  EXPECT_DOUBLE_EQ(m.rho, 1.0);
  EXPECT_DOUBLE_EQ(m.ux, 1e-3);
  EXPECT_DOUBLE_EQ(m.uz, -2e-3);
}

TEST(D3Q19, WeightsAndIsotropy) {
  double sw = 0, m2[3][3] = {};
  for (int i = 0; i < Q; ++i) {
    sw += w[i];
    EXPECT_EQ(c[opposite(i)][0], -c[i][0]);
    EXPECT_EQ(c[opposite(i)][1], -c[i][1]);
    EXPECT_EQ(c[opposite(i)][2], -c[i][2]);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) m2[a][b] += w[i] * c[i][a] * c[i][b];
  }
  EXPECT_NEAR(sw, 1.0, 1e-15);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(m2[a][b], a == b ? cs2 : 0.0, 1e-15);
}
