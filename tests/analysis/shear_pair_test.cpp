#include "analysis/shear_pair.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace softpair::analysis;

namespace {
// Capsule 0 at (X/2 ... ) and capsule 1 mirrored through the origin, so dx = -2 x0(t), dz = -2 z0(t).
PairTrajectory mirrored(int n, double (*half_dx)(double), double (*half_dz)(double), double box = 12.5) {
  PairTrajectory t;
  t.box_x = box;
  for (int i = 0; i < n; ++i) {
    const double s = 30.0 * i / (n - 1);
    t.strain.push_back(s);
    t.x[0].push_back(-half_dx(s));
    t.x[1].push_back(half_dx(s));
    t.z[0].push_back(-half_dz(s));
    t.z[1].push_back(half_dz(s));
  }
  return t;
}
}  // namespace

// dx runs from -4 through zero to +6: a passing pair; the window ends where
// |dx| reaches half the box (6.25).
TEST(ShearPair, ClassifiesAPassingTrajectory) {
  const auto t = mirrored(301, [](double s) { return -2.0 + 0.25 * s; }, [](double s) { return 0.1 + 0.02 * s; });
  const PairAnalysis p = analysePair(t);
  EXPECT_EQ(p.outcome, PairOutcome::Passing);
  EXPECT_FALSE(p.swapped);
  EXPECT_NEAR(p.min_abs_dx, 0.0, 1e-12);
  EXPECT_NEAR(p.strain_at_min, 8.0, 1e-12);
  EXPECT_NEAR(p.window_end, 20.5, 0.1 + 1e-12);  // dx = 0.5 s - 4 = 6.25
  EXPECT_NEAR(p.final_dx, 6.25, 0.05);
}

// |dx| falls from 4 to 3.3 and grows again while dz changes sign: reversing.
TEST(ShearPair, ClassifiesAReversingTrajectory) {
  const auto t = mirrored(301, [](double s) { return -(1.65 + 0.01 * (s - 6) * (s - 6)); },
                          [](double s) { return 0.1 - 0.02 * s; });
  const PairAnalysis p = analysePair(t);
  EXPECT_EQ(p.outcome, PairOutcome::Reversing);
  EXPECT_TRUE(p.swapped);
  EXPECT_NEAR(p.min_abs_dx, 3.3, 1e-12);
  EXPECT_NEAR(p.strain_at_min, 6.0, 1e-12);
}

// A start farther apart than half the box (the digitised Doddi & Bagchi
// configuration, dx0 = -8a in 12.5a): the window runs until |dx| is back at 8a.
TEST(ShearPair, AStartBeyondHalfTheBoxKeepsItsWindow) {
  const auto t = mirrored(301, [](double s) { return -(2.5 + 0.01 * (s - 12) * (s - 12)); },
                          [](double s) { return 0.2 - 0.02 * s; });
  const PairAnalysis p = analysePair(t);
  EXPECT_EQ(p.outcome, PairOutcome::Reversing);
  EXPECT_NEAR(p.min_abs_dx, 5.0, 1e-12);
  EXPECT_NEAR(p.window_end, 24.0, 0.1 + 1e-12);
}

// Still approaching when the data end: neither outcome may be claimed.
TEST(ShearPair, AnUnfinishedApproachIsUndecided) {
  const auto t = mirrored(31, [](double s) { return -2.0 + 0.01 * s; }, [](double) { return 0.1; });
  EXPECT_EQ(analysePair(t).outcome, PairOutcome::Undecided);
}

TEST(ShearPair, RefusesMalformedInput) {
  PairTrajectory t = mirrored(11, [](double) { return -2.0; }, [](double) { return 0.1; });
  t.z[1].pop_back();
  EXPECT_THROW(analysePair(t), std::invalid_argument);
  const auto level = mirrored(11, [](double) { return 0.0; }, [](double) { return 0.1; });
  EXPECT_THROW(analysePair(level), std::invalid_argument);
}
