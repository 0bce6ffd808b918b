// Oscillation analysis (lib/analysis/oscillation.hpp) on synthetic damped
// oscillations with known frequency, damping and extrema.
#include "analysis/oscillation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace softpair::analysis;

namespace {
constexpr double kPi = 3.141592653589793;

// y = e + A exp(-g t) cos(w t), sampled every dt on [0, T], plus an optional
// ripple (amplitude r, period 2.3 dt-ish) standing for output noise.
Curve damped(double e, double A, double g, double w, double T, double dt, double r = 0) {
  Curve c;
  for (double t = 0; t <= T + 1e-9; t += dt) {
    c.x.push_back(t);
    c.y.push_back(e + A * std::exp(-g * t) * std::cos(w * t) + r * std::sin(2.7 * t / dt));
  }
  return c;
}
}  // namespace

TEST(Oscillation, ExtremaOfADampedCosineAreWhereTheTheorySaysAndAlternate) {
  // d/dt [e^{-gt} cos wt] = 0 at tan(wt) = -g/w: t_k = (k pi - atan(g/w)) / w.
  const double g = 0.01, w = 2 * kPi / 40;
  const auto c = damped(3, 1, g, w, 400, 0.5);
  const auto ex = findExtrema(c, 1e-3);
  ASSERT_GE(ex.size(), 18u);
  for (std::size_t k = 0; k < ex.size(); ++k) {
    const double t_k = ((k + 1) * kPi - std::atan(g / w)) / w;
    EXPECT_NEAR(ex[k].t, t_k, 0.02) << k;
    EXPECT_EQ(ex[k].maximum, k % 2 == 1) << k;  // the first is the minimum at about t = 20
    EXPECT_NEAR(ex[k].y, 3 + std::exp(-g * t_k) * std::cos(w * t_k), 1e-4) << k;
  }
}

TEST(Oscillation, OutputNoiseBelowTheSwingDoesNotMakeExtrema) {
  const double g = 0.01, w = 2 * kPi / 40;
  const auto clean = findExtrema(damped(3, 1, g, w, 400, 0.5), 1e-3);
  const auto noisy = findExtrema(damped(3, 1, g, w, 400, 0.5, 1e-4), 1e-2);
  ASSERT_EQ(noisy.size(), clean.size());
  for (std::size_t k = 0; k < clean.size(); ++k) EXPECT_NEAR(noisy[k].t, clean[k].t, 0.6) << k;
  EXPECT_THROW(findExtrema(damped(3, 1, g, w, 400, 0.5), 0), std::invalid_argument);
}

TEST(Oscillation, FirstMinimumIsTheAxialAttractionTime) {
  // dx from 3a: 2a + 1a e^{-t/50} cos(2 pi t / 40): first minimum at (pi - atan(g/w))/w
  const double g = 1.0 / 50, w = 2 * kPi / 40;
  double v = 0;
  const double t1 = (kPi - std::atan(g / w)) / w;
  EXPECT_NEAR(firstMinimumTime(damped(2, 1, g, w, 300, 0.5), 1e-3, &v), t1, 0.02);
  EXPECT_NEAR(v, 2 + std::exp(-g * t1) * std::cos(w * t1), 1e-4);
  // a pair that only drifts apart has none
  Curve mono;
  for (int i = 0; i < 100; ++i) mono.x.push_back(i), mono.y.push_back(3 + 0.05 * i);
  EXPECT_TRUE(std::isnan(firstMinimumTime(mono, 1e-3)));
}

TEST(Oscillation, FrequencyFromPeriodsAndFromTheFft) {
  const double g = 0.002, w = 2 * kPi / 37;
  const auto f = oscillationFrequency(damped(3, 1, g, w, 1000, 0.5), 0, 1e-3);
  EXPECT_NEAR(f.omega, w, 1e-4);
  EXPECT_LT(f.omega_err, 1e-4);
  EXPECT_GE(f.periods, 2 * 25);
  // the FFT's bin width is 2 pi / 1000 = 0.0063; interpolated, within a third of it
  EXPECT_NEAR(f.omega_fft, w, 0.01 * w);  // issue 17: fits recover known parameters to 1 %
  // from a later start only the periods after it count
  const auto late = oscillationFrequency(damped(3, 1, g, w, 1000, 0.5), 500, 1e-3);
  EXPECT_LT(late.periods, f.periods);
  EXPECT_NEAR(late.omega, w, 1e-4);
  EXPECT_THROW(oscillationFrequency(damped(3, 1, g, w, 1000, 0.5), 990, 1e-3), std::invalid_argument);
}

namespace {
// Omega from the extrema's spacing alone (the damping test's series).
double f_omega_check(const std::vector<Extremum>& ex) {
  return 2 * kPi / (2 * (ex.back().t - ex.front().t) / double(ex.size() - 1));
}
}  // namespace

TEST(Oscillation, DampingFitRecoversRateAndEquilibriumWithStandardErrors) {
  // Extrema of e + A e^{-gt} cos wt lie on e +- A cos(atan(g/w)) e^{-gt}:
  // the model exactly, so the fit returns g and e to the refinement's accuracy.
  const double g = 0.012, w = 2 * kPi / 30;
  const auto ex = findExtrema(damped(2.9, 0.8, g, w, 400, 0.25), 1e-4);
  const auto fit = fitDamping(ex, 2);
  EXPECT_TRUE(fit.converged);
  EXPECT_NEAR(fit.gamma, g, 0.01 * g);  // issue 17: to 1 %
  EXPECT_NEAR(fit.y_eq, 2.9, 1e-4);
  EXPECT_NEAR(f_omega_check(ex), w, 0.01 * w);
  EXPECT_NEAR(fit.amplitude, 0.8 * std::cos(std::atan(g / w)) * std::exp(-g * fit.t0), 2e-3);
  // two periods (four extrema) skipped: t0 is the fifth extremum's time
  EXPECT_NEAR(fit.t0, ex[4].t, 1e-12);
  EXPECT_EQ(fit.points, int(ex.size()) - 4);
  EXPECT_LT(fit.gamma_err, 1e-4);
  // a noisy oscillation: the error grows and still covers the truth
  const auto noisy = fitDamping(findExtrema(damped(2.9, 0.8, g, w, 400, 0.25, 2e-3), 1e-2), 2);
  EXPECT_GT(noisy.gamma_err, fit.gamma_err);
  EXPECT_NEAR(noisy.gamma, g, 4 * noisy.gamma_err + 1e-4);
  EXPECT_THROW(fitDamping(std::vector<Extremum>(ex.begin(), ex.begin() + 6), 2), std::invalid_argument);
}

TEST(Oscillation, FocusingTimeIsTheLastTimeOutsideTheBand) {
  Curve c;
  for (int i = 0; i <= 200; ++i) c.x.push_back(i), c.y.push_back(std::exp(-i / 10.0));
  // e^{-t/10} > 0.01 up to t = 10 ln 100 = 46.05: the last sample outside is t = 46
  EXPECT_DOUBLE_EQ(focusingTime(c, 0, 0.01), 46);
  EXPECT_DOUBLE_EQ(focusingTime(c, 0, 0.1), 23);
  EXPECT_DOUBLE_EQ(focusingTime(c, 0, 2), 0);  // never outside
  EXPECT_TRUE(std::isnan(focusingTime(c, 0.5, 0.01)));  // ends outside
}

TEST(Oscillation, ExponentialLawOfTheAttractionTime) {
  std::vector<double> x, t;
  for (int d = 3; d <= 11; ++d) x.push_back(d), t.push_back(5 * std::exp(0.85 * d));
  const auto law = fitExponentialLaw(x, t);
  EXPECT_NEAR(law.rate, 0.85, 1e-12);
  EXPECT_NEAR(law.prefactor, 5, 1e-9);
  EXPECT_LT(law.rate_err, 1e-10);
  // +-10 % scatter alternating: the rate stays within its standard error band
  for (std::size_t i = 0; i < t.size(); ++i) t[i] *= (i % 2 ? 1.1 : 0.9);
  const auto noisy = fitExponentialLaw(x, t);
  EXPECT_GT(noisy.rate_err, 1e-3);
  EXPECT_NEAR(noisy.rate, 0.85, 3 * noisy.rate_err);
  EXPECT_THROW(fitExponentialLaw({1, 2}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(fitExponentialLaw({1, 2, 3}, {1, -2, 3}), std::invalid_argument);
}
