// Pair dynamics (lib/analysis/pair_dynamics.hpp) on a synthetic stable pair
// with known attraction time, frequency, damping and focusing times.
#include "analysis/pair_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace softpair::analysis;

namespace {
constexpr double kPi = 3.141592653589793;

PairCriteria criteria() {
  PairCriteria c;
  c.box_length_a = 35;
  c.h_over_a = 2.5;
  return c;
}

// dx = 2.8a + 0.8a e^{-g t} cos(w t); z_lead = 0.3h + 0.05h e^{-t/40}, z_lag mirrored.
PairSeries stablePair(double g, double w, double T) {
  PairSeries s;
  for (double t = 0; t <= T + 1e-9; t += 1.0) {
    s.t.push_back(t);
    s.x_lead_a.push_back(t);
    s.x_lag_a.push_back(t - (2.8 + 0.8 * std::exp(-g * t) * std::cos(w * t)));
    s.z_lead_h.push_back(0.3 + 0.05 * std::exp(-t / 40));
    s.z_lag_h.push_back(-0.31 - 0.05 * std::exp(-t / 40));
  }
  return s;
}
}  // namespace

TEST(PairDynamics, RecoversAttractionTimeFrequencyDampingAndFocusing) {
  const double g = 0.01, w = 2 * kPi / 35;
  const auto d = pairDynamics(stablePair(g, w, 1200), criteria(), false);
  EXPECT_EQ(d.c.type, PairType::Capture);
  EXPECT_TRUE(d.settled);
  EXPECT_NEAR(d.dx_eq_a, 2.8, 2e-3);
  EXPECT_NEAR(d.z_lead_eq_h, 0.3, 1e-3);
  EXPECT_NEAR(d.z_lag_eq_h, -0.31, 1e-3);
  // first minimum of e^{-gt} cos wt: (pi - atan(g/w)) / w
  EXPECT_NEAR(d.t_ax, (kPi - std::atan(g / w)) / w, 0.05);
  ASSERT_TRUE(d.has_frequency);
  EXPECT_NEAR(d.omega.omega, w, 0.01 * w);
  EXPECT_NEAR(d.omega.omega_fft, w, 0.05 * w);  // a decaying signal: the FFT peak is broad
  ASSERT_TRUE(d.has_damping);
  EXPECT_NEAR(d.damping.gamma, g, 0.01 * g);
  EXPECT_NEAR(d.damping.y_eq, 2.8, 1e-3);
  EXPECT_GT(d.first_swing_a, 0.8);  // max after the first minimum minus that minimum
  // axial focusing at 0.05a: the envelope 0.8 e^{-gt} reaches 0.05 at t = ln(16)/g = 277
  EXPECT_GT(d.t_focus_axial[1], 277 - 35);
  EXPECT_LT(d.t_focus_axial[1], 278);
  // the tighter the tolerance, the later
  EXPECT_GT(d.t_focus_axial[0], d.t_focus_axial[1]);
  EXPECT_LT(d.t_focus_axial[2], d.t_focus_axial[1]);
  // lateral at 0.05a = 0.02h: 0.05 e^{-t/40} > 0.02 until t = 40 ln 2.5 = 36.7
  EXPECT_DOUBLE_EQ(d.t_focus_lateral[1], 36);
  // lateral before axial (the paper's Fig. 12c)
  EXPECT_LT(d.t_focus_lateral[1], d.t_focus_axial[1]);
}

TEST(PairDynamics, NoOscillationNoFit) {
  // a pair that separates monotonically to scatter: no t_ax, no frequency, no damping
  PairSeries s;
  for (double t = 0; t <= 300; t += 1.0) {
    s.t.push_back(t);
    s.x_lead_a.push_back(t);
    s.x_lag_a.push_back(t - (3 + 0.05 * t));
    s.z_lead_h.push_back(0.1);
    s.z_lag_h.push_back(0.4);
  }
  const auto d = pairDynamics(s, criteria(), true);
  EXPECT_EQ(d.c.type, PairType::Scatter);
  EXPECT_TRUE(std::isnan(d.t_ax));
  EXPECT_FALSE(d.has_frequency);
  EXPECT_FALSE(d.has_damping);
}
