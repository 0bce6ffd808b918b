// The approach law of pairs beyond the interaction range
// (lib/analysis/pair_approach.hpp) on synthetic |dx|(t) that follow a known
// law exactly: d|dx|/dt = -v5 exp(-k (|dx| - 5)), whose solution is
// exp(k (|dx| - 5)) = exp(k (d0 - 5)) - k v5 t.
#include "analysis/pair_approach.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace softpair::analysis;

namespace {

constexpr double kV5 = 8e-4, kK = 0.6;  // the La = 10 map's law (session 28: 8.4e-4, 0.60)

struct Series {
  std::vector<double> t, d;
};

// |dx| from d0 at t = 0, output every dt t_ad up to t_end.
Series onLaw(double d0, double t_end, double dt = 2) {
  Series s;
  for (double t = 0; t <= t_end + 1e-9; t += dt) {
    s.t.push_back(t);
    s.d.push_back(5 + std::log(std::exp(kK * (d0 - 5)) - kK * kV5 * t) / kK);
  }
  return s;
}

}  // namespace

TEST(PairApproach, FitRecoversTheLawFromWindowsBetweenTFromAndTTo) {
  const ApproachOptions opt;  // 500-1000 t_ad, windows of 100, reference 5a
  std::vector<ApproachWindow> w;
  for (double d0 : {6.5, 7.0, 8.0, 9.0}) {
    const Series s = onLaw(d0, 1500);
    const auto wi = approachWindows(s.t, s.d, 5, opt);
    EXPECT_EQ(wi.size(), 5u) << d0;  // all five windows beyond 5a and falling
    for (const auto& x : wi) EXPECT_LE(x.t_b, opt.t_to);  // nothing past the map's bound is fitted
    w.insert(w.end(), wi.begin(), wi.end());
  }
  const ApproachLaw law = fitApproachLaw(w, opt.ref_a);
  ASSERT_TRUE(law.fitted);
  EXPECT_EQ(law.windows, 20);
  // The window's mean speed at the mean of its ends' distances differs from
  // the law by O((k dd)^2) with dd <= 0.1a per window here: 1e-3 relative.
  EXPECT_NEAR(law.v_ref / kV5, 1, 1e-3);
  EXPECT_NEAR(law.k / kK, 1, 1e-3);
  EXPECT_LT(law.rms_ln, 1e-3);
}

TEST(PairApproach, PredictedCrossingMatchesTheSeries) {
  const ApproachOptions opt;
  const Series s = onLaw(7.0, 6000);
  ApproachLaw law;
  law.v_ref = kV5, law.k = kK, law.ref_a = 5, law.fitted = true;
  const double d_to = valueAt(s.t, s.d, opt.t_to);
  const double predicted = opt.t_to + approachTime(law, d_to, opt.target_a);
  const double measured = firstCrossing(s.t, s.d, opt.target_a, opt.t_to);
  ASSERT_GT(measured, 0);
  EXPECT_NEAR(measured, predicted, 2.0);  // the series' output interval
  // and from the start: the exact solution's time to 4.5a
  const double exact = (std::exp(kK * 2) - std::exp(kK * -0.5)) / (kK * kV5);
  EXPECT_NEAR(approachTime(law, 7.0, 4.5) / exact, 1, 1e-12);
  EXPECT_EQ(approachTime(law, 4.0, 4.5), 0);
}

TEST(PairApproach, OnlyPairsApartAtTheBoundAndFallingWindowsCount) {
  const ApproachOptions opt;
  const double range = 5;
  // apart over the last window before t_to, series past t_to: counts
  const Series apart = onLaw(7.0, 1500);
  EXPECT_TRUE(apartAtBound(apart.t, apart.d, range, 200, opt));
  // a pair frozen apart, its run ended by the stop rule at 600 t_ad: counts, one window
  const Series frozen = onLaw(9.0, 600);
  EXPECT_TRUE(apartAtBound(frozen.t, frozen.d, range, 200, opt));
  EXPECT_EQ(approachWindows(frozen.t, frozen.d, range, opt).size(), 1u);  // [500, 600] only
  // a run that ended before t_from + window has no window to give
  const Series early = onLaw(9.0, 590);
  EXPECT_FALSE(apartAtBound(early.t, early.d, range, 200, opt));
  EXPECT_TRUE(approachWindows(early.t, early.d, range, opt).empty());
  // within reach at the bound (a capture)
  Series in = onLaw(5.3, 1500);
  EXPECT_FALSE(apartAtBound(in.t, in.d, range, 200, opt));
  // a pair separating: no falling window
  Series out = apart;
  for (std::size_t i = 0; i < out.d.size(); ++i) out.d[i] = 6 + 1e-3 * out.t[i];
  EXPECT_TRUE(approachWindows(out.t, out.d, range, opt).empty());
  EXPECT_FALSE(fitApproachLaw({}, 5).fitted);
  EXPECT_THROW(approachTime(ApproachLaw{}, 6, 4.5), std::invalid_argument);
  EXPECT_EQ(firstCrossing(apart.t, apart.d, 4.5, opt.t_to), -1);  // still beyond 4.5a at 1500 t_ad
}
