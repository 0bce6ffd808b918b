// Lateral migration analysis (lib/analysis/migration.hpp) on synthetic
// trajectories with known answers.
#include "analysis/migration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

using namespace softpair::analysis;

namespace {

// A capsule relaxing exponentially from (y0, z0) towards (ye, ze) with time
// constant T, sampled every dt up to t_end.
CrossSectionTrajectory relaxing(double y0, double z0, double ye, double ze, double T, double dt, double t_end) {
  CrossSectionTrajectory tr;
  for (double t = 0; t <= t_end + 1e-9; t += dt) {
    const double f = std::exp(-t / T);
    tr.t.push_back(t);
    tr.y.push_back(ye + (y0 - ye) * f);
    tr.z.push_back(ze + (z0 - ze) * f);
  }
  return tr;
}

TEST(Migration, FindsWhenAndWhereARelaxingCapsuleSettles) {
  // From (0.1, 0.5) towards (0.3, 0.3) on the diagonal, T = 40: the speed is
  // |Δ| e^{-t/T} / T with |Δ| = sqrt(0.04 + 0.04); it falls below v at
  // t* = T ln(|Δ| / (T v)).
  const double T = 40, v = 2e-5, dt = 1.0;
  const auto tr = relaxing(0.1, 0.5, 0.3, 0.3, T, dt, 1500);
  EquilibriumCriterion c;
  c.max_speed = v;
  c.window = 100;
  const Equilibrium e = findEquilibrium(tr, c);
  ASSERT_TRUE(e.reached);
  const double t_star = T * std::log(std::sqrt(0.08) / (T * v));
  // finite differences over dt: the sampled speed is the mean over the
  // interval, so the crossing is within one sample of t*
  EXPECT_NEAR(e.t_reached, t_star, 1.5 * dt);
  EXPECT_NEAR(e.y, 0.3, 1e-3);
  EXPECT_NEAR(e.z, 0.3, 1e-3);
  EXPECT_EQ(e.type, EquilibriumType::Diagonal);
  EXPECT_LT(e.off_line, 1e-3);
  EXPECT_LE(e.max_speed_seen, v);
}

TEST(Migration, NotReachedWhenTheWindowDoesNotFitOrItStillMoves) {
  EquilibriumCriterion c;
  c.max_speed = 2e-5;
  c.window = 100;
  // settles at t* ~ 231 but the series ends at 300: the window does not fit
  EXPECT_FALSE(findEquilibrium(relaxing(0.1, 0.5, 0.3, 0.3, 40, 1.0, 300), c).reached);
  // a slow drift at 1e-4 w/t_ad never settles
  CrossSectionTrajectory drift;
  for (int i = 0; i <= 1000; ++i) {
    drift.t.push_back(i);
    drift.y.push_back(1e-4 * i);
    drift.z.push_back(0.2);
  }
  EXPECT_FALSE(findEquilibrium(drift, c).reached);
  // a capsule that passes slowly through a point and moves on is not settled there
  CrossSectionTrajectory pause = relaxing(0.0, 0.5, 0.0, 0.2, 10, 1.0, 600);
  for (std::size_t i = 0; i < pause.t.size(); ++i)
    if (pause.t[i] > 400) pause.z[i] -= 1e-3 * (pause.t[i] - 400);
  EXPECT_FALSE(findEquilibrium(pause, c).reached);
}

TEST(Migration, ClassifiesCentreFaceAxisDiagonal) {
  double off = 0;
  EXPECT_EQ(classifyPosition(0.005, -0.01, 0.02, &off), EquilibriumType::Centre);
  EXPECT_EQ(classifyPosition(0.0, 0.42, 0.02, &off), EquilibriumType::FaceAxis);
  EXPECT_EQ(classifyPosition(-0.41, 0.015, 0.02, &off), EquilibriumType::FaceAxis);
  EXPECT_NEAR(off, 0.015, 1e-15);
  EXPECT_EQ(classifyPosition(0.30, -0.31, 0.02, &off), EquilibriumType::Diagonal);
  EXPECT_NEAR(off, 0.01 / std::sqrt(2.0), 1e-15);
  EXPECT_EQ(classifyPosition(0.2, 0.35, 0.02, &off), EquilibriumType::Other);
  EXPECT_NEAR(off, 0.15 / std::sqrt(2.0), 1e-12);  // nearest line: the diagonal
}

// A capsule on the slow manifold at radius r, its angle theta from the
// face axis following a given law theta(t), at a quadrant's signs (sy, sz).
CrossSectionTrajectory onCircle(double r, std::function<double(double)> theta, double t_end, double dt = 2.0,
                                double sy = 1, double sz = 1) {
  CrossSectionTrajectory tr;
  for (double t = 0; t <= t_end + 1e-9; t += dt) {
    tr.t.push_back(t);
    tr.y.push_back(sy * r * std::cos(theta(t)));
    tr.z.push_back(sz * r * std::sin(theta(t)));
  }
  return tr;
}
// The leading symmetric mode, dtheta/dt = A sin 4theta, integrated exactly.
double leadingMode(double t, double theta0, double A) { return 0.5 * std::atan(std::tan(2 * theta0) * std::exp(4 * A * t)); }

TEST(Migration, AngularDriftFindsTheLineACapsuleHeadsFor) {
  const double deg = std::atan(1.0) / 45;
  // Towards the diagonal (Fig. 4a's La = 10: A = 9.4e-5 at 0.43w) from 20 deg
  // over 3000 t_ad, in the quadrant (y < 0, z > 0) with y and z swapped
  // (|y| < |z|): theta is measured from the nearer face axis either way.
  {
    const double A = 9.4e-5, r = 0.43;
    auto tr = onCircle(r, [&](double t) { return leadingMode(t, 20 * deg, A); }, 3000, 2.0, -1, 1);
    std::swap(tr.y, tr.z);
    const AngularDrift d = fitAngularDrift(tr);
    ASSERT_TRUE(d.fitted) << d.reason;
    EXPECT_NEAR(d.A, A, 0.01 * A);
    EXPECT_NEAR(d.A_first, A, 0.01 * A);
    EXPECT_NEAR(d.A_second, A, 0.01 * A);
    EXPECT_GT(d.r2, 0.9999);
    EXPECT_EQ(d.heading, EquilibriumType::Diagonal);
    // within 0.02w of the diagonal when theta = 45 deg - asin(0.02 / r)
    const double th_line = 45 * deg - std::asin(0.02 / r);
    const double t_line = (std::log(std::tan(2 * th_line)) - std::log(std::tan(40 * deg))) / (4 * A);
    EXPECT_NEAR(3000 + d.t_to_line, t_line, 0.01 * t_line);
    EXPECT_NEAR(d.t_from, 1500, 1e-9);
  }
  // Towards the face axis (Fig. 4b's La = 100: A = -2e-4 at 0.48w).
  {
    const double A = -2e-4;
    const auto tr = onCircle(0.48, [&](double t) { return leadingMode(t, 30 * deg, A); }, 3000, 2.0, 1, -1);
    const AngularDrift d = fitAngularDrift(tr);
    ASSERT_TRUE(d.fitted) << d.reason;
    EXPECT_NEAR(d.A, A, 0.01 * std::fabs(A));
    EXPECT_EQ(d.heading, EquilibriumType::FaceAxis);
    EXPECT_GT(d.t_to_line, 0);
  }
  // An equilibrium off the lines, at 30 deg (dtheta/dt = -k (theta - 30 deg)):
  // the leading mode does not hold; its A falls from the tail's first half
  // to its second, which is how a summary tells the two apart.
  {
    const auto tr = onCircle(0.4, [&](double t) { return (30 + 10 * std::exp(-t / 1000)) * deg; }, 3000);
    const AngularDrift d = fitAngularDrift(tr);
    ASSERT_TRUE(d.fitted);
    EXPECT_LT(std::fabs(d.A_second), 0.7 * std::fabs(d.A_first));
  }
}

TEST(Migration, AngularDriftNeedsTheSlowManifold) {
  const double deg = std::atan(1.0) / 45;
  // Near the centre: no angle followed.
  auto d = fitAngularDrift(onCircle(0.05, [&](double) { return 20 * deg; }, 1000));
  EXPECT_FALSE(d.fitted);
  EXPECT_EQ(d.heading, EquilibriumType::Centre);
  // On the face axis already.
  d = fitAngularDrift(onCircle(0.4, [&](double t) { return 10 * deg * std::exp(-t / 100); }, 1000));
  EXPECT_FALSE(d.fitted);
  EXPECT_EQ(d.heading, EquilibriumType::FaceAxis);
  // Still migrating radially over the tail (r from 0.2 to 0.4w).
  CrossSectionTrajectory radial;
  for (double t = 0; t <= 1000; t += 2) {
    const double r = 0.4 - 0.2 * std::exp(-t / 500);
    radial.t.push_back(t), radial.y.push_back(r * std::cos(20 * deg)), radial.z.push_back(r * std::sin(20 * deg));
  }
  d = fitAngularDrift(radial);
  EXPECT_FALSE(d.fitted);
  EXPECT_EQ(d.heading, EquilibriumType::Other);
  AngularDriftOptions bad;
  bad.tail_fraction = 0;
  EXPECT_THROW(fitAngularDrift(radial, bad), std::invalid_argument);
  EXPECT_THROW(fitAngularDrift({{0, 1}, {0.3, 0.3}, {0.1, 0.1}}), std::invalid_argument);
}

// A capsule on a line at angle phi from the y axis (pi/4: the diagonal, 0: the
// face axis z = 0) whose radius relaxes r_eq + B exp(-t / T), with a lattice-
// like jitter of amplitude `jitter` (deterministic, period 7.3 t_ad).
CrossSectionTrajectory onLine(double phi, double r_eq, double B, double T, double dt, double t_end, double jitter) {
  CrossSectionTrajectory tr;
  for (double t = 0; t <= t_end + 1e-9; t += dt) {
    const double r = r_eq + B * std::exp(-t / T) + jitter * std::sin(2 * M_PI * t / 7.3);
    tr.t.push_back(t);
    tr.y.push_back(r * std::cos(phi));
    tr.z.push_back(r * std::sin(phi));
  }
  return tr;
}

TEST(Migration, RadialApproachRecoversTheEquilibriumFromTwoRelaxationTimes) {
  // The Fig. 4 speed-accuracy runs: released on the diagonal 0.005-0.02w from
  // r_eq, T of a few hundred t_ad, 600 t_ad, output every 2 t_ad; the fit
  // starts after the release transient (t_from = 20 t_ad).
  for (double B : {0.02, -0.015, 0.005}) {
    const auto tr = onLine(M_PI / 4, 0.58, B, 350, 2.0, 600, 0);
    const RadialApproach a = fitRadialApproach(tr);
    ASSERT_TRUE(a.fitted) << a.reason;
    EXPECT_TRUE(a.decided);
    EXPECT_EQ(a.line, EquilibriumType::Diagonal);
    EXPECT_NEAR(a.r_eq, 0.58, 1e-9);
    EXPECT_NEAR(a.T, 350, 350 * 1e-6);
    // B is r - r_eq at t_from
    EXPECT_NEAR(a.B, B * std::exp(-20.0 / 350), 1e-9);
    EXPECT_NEAR(a.relaxations, 580.0 / 350, 1e-9);
    EXPECT_NEAR(a.r_eq_shift, 0, 1e-9);  // one exponential: the late refit agrees
  }
  // With jitter of 2e-5 w (the centroid's lattice ripple) r_eq stays within
  // 1 % of the offset and the quoted error is of the size of the miss.
  const auto tr = onLine(0.0, 0.45, 0.01, 300, 2.0, 600, 2e-5);
  const RadialApproach a = fitRadialApproach(tr);
  ASSERT_TRUE(a.fitted) << a.reason;
  EXPECT_EQ(a.line, EquilibriumType::FaceAxis);
  EXPECT_NEAR(a.r_eq, 0.45, 1e-4);
  EXPECT_NEAR(a.T, 300, 3.0);
  EXPECT_GT(a.r_eq_err, 0);
  EXPECT_LT(std::fabs(a.r_eq - 0.45), 10 * a.r_eq_err + 1e-7);
  EXPECT_NEAR(a.rms, 2e-5 / std::sqrt(2.0), 3e-6);
}

TEST(Migration, RadialApproachIsUndecidedOrRefusedWhereItCannotHold) {
  // Fitted over half a relaxation time: fitted but not decided.
  const RadialApproach shortRun = fitRadialApproach(onLine(M_PI / 4, 0.58, 0.02, 1200, 2.0, 600, 0));
  ASSERT_TRUE(shortRun.fitted) << shortRun.reason;
  EXPECT_FALSE(shortRun.decided);
  EXPECT_NEAR(shortRun.r_eq, 0.58, 1e-6);
  // Two modes (a fast one and a slow one still going): the late refit moves
  // r_eq, so it is fitted but not decided.
  CrossSectionTrajectory two = onLine(M_PI / 4, 0.58, 0.02, 100, 2.0, 600, 0);
  for (std::size_t i = 0; i < two.t.size(); ++i) {
    const double dr = 0.02 * std::exp(-two.t[i] / 1500);
    two.y[i] += dr * std::cos(M_PI / 4), two.z[i] += dr * std::sin(M_PI / 4);
  }
  const RadialApproach t2 = fitRadialApproach(two);
  ASSERT_TRUE(t2.fitted) << t2.reason;
  EXPECT_GT(std::fabs(t2.r_eq_shift), 1e-3) << t2.r_eq_shift;
  EXPECT_FALSE(t2.decided);
  EXPECT_NE(t2.reason.find("does not hold"), std::string::npos) << t2.reason;
  // A start off every line (Fig. 4's (0.4, 0.2)w): no radial fit.
  CrossSectionTrajectory off = onLine(0.4636, 0.447, 0.01, 300, 2.0, 600, 0);
  EXPECT_FALSE(fitRadialApproach(off).fitted);
  // A capsule that leaves the diagonal.
  CrossSectionTrajectory leaves = onLine(M_PI / 4, 0.58, 0.02, 300, 2.0, 600, 0);
  for (std::size_t i = 0; i < leaves.t.size(); ++i) leaves.z[i] -= 1e-4 * leaves.t[i];
  const RadialApproach l = fitRadialApproach(leaves);
  EXPECT_FALSE(l.fitted);
  EXPECT_NE(l.reason.find("leaves"), std::string::npos) << l.reason;
  // An oscillating radius is no exponential approach.
  CrossSectionTrajectory ring = onLine(M_PI / 4, 0.58, 0, 300, 2.0, 600, 0);
  for (std::size_t i = 0; i < ring.t.size(); ++i) {
    const double dr = 0.01 * std::cos(2 * M_PI * ring.t[i] / 250);
    ring.y[i] += dr * std::cos(M_PI / 4), ring.z[i] += dr * std::sin(M_PI / 4);
  }
  const RadialApproach o = fitRadialApproach(ring);
  EXPECT_FALSE(o.fitted);
  EXPECT_NE(o.reason.find("monoton"), std::string::npos) << o.reason;
  RadialApproachOptions bad;
  bad.min_relaxations = 0;
  EXPECT_THROW(fitRadialApproach(ring, bad), std::invalid_argument);
  bad = {};
  bad.max_shift = -1;
  EXPECT_THROW(fitRadialApproach(ring, bad), std::invalid_argument);
}

TEST(Migration, RefusesBadInput) {
  CrossSectionTrajectory tr{{0, 1}, {0, 0}, {0, 0}};
  EXPECT_THROW(findEquilibrium(tr, {}), std::invalid_argument);  // 2 samples
  tr = {{0, 2, 1}, {0, 0, 0}, {0, 0, 0}};
  EXPECT_THROW(findEquilibrium(tr, {}), std::invalid_argument);  // time not increasing
  tr = {{0, 1, 2}, {0, 0}, {0, 0, 0}};
  EXPECT_THROW(findEquilibrium(tr, {}), std::invalid_argument);  // lengths differ
  EquilibriumCriterion bad;
  bad.window = 0;
  EXPECT_THROW(findEquilibrium({{0, 1, 2}, {0, 0, 0}, {0, 0, 0}}, bad), std::invalid_argument);
}

}  // namespace
