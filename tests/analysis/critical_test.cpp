// The critical-La analysis (lib/analysis/critical.hpp) on synthetic series
// with known answers.
#include "analysis/critical.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

using namespace softpair::analysis;

namespace {

// z = z0 exp(λ t) sampled every 2 t_ad, after a transient that decays as
// exp(-t/10) (the release: left out by t_from).
void series(double z0, double lambda, double t_end, std::vector<double>& t, std::vector<double>& z, double noise = 0) {
  t.clear(), z.clear();
  for (int i = 0; 2.0 * i <= t_end; ++i) {
    const double ti = 2.0 * i;
    t.push_back(ti);
    const double wobble = noise * std::sin(1.7 * i);  // deterministic scatter, relative
    z.push_back(z0 * std::exp(lambda * ti) * (1 + wobble) + 0.3 * z0 * std::exp(-ti / 10));
  }
}

TEST(LateralGrowthRate, RecoversDecayAndGrowthRates) {
  std::vector<double> t, z;
  for (double lambda : {-0.004, -0.0005, 0.0003, 0.002}) {
    series(0.02, lambda, 600, t, z);
    const GrowthRate g = lateralGrowthRate(t, z, 100, 0.05);  // transient e^-10 of z0 by t = 100
    EXPECT_NEAR(g.rate, lambda, 2e-6) << lambda;
    EXPECT_LT(g.rate_err, 1e-6);
    EXPECT_EQ(g.t_from, 100);
  }
  // A negative side is the mirror image.
  series(-0.02, -0.003, 600, t, z);
  EXPECT_NEAR(lateralGrowthRate(t, z, 100, 0.05).rate, -0.003, 2e-6);
}

TEST(LateralGrowthRate, StopsAtTheLinearRegimeAndReportsScatter) {
  std::vector<double> t, z;
  series(0.02, 0.004, 600, t, z);  // |z| passes 0.05 at t = ln(2.5)/0.004 = 229
  const GrowthRate g = lateralGrowthRate(t, z, 100, 0.05);
  EXPECT_LE(g.t_to, 230);
  EXPECT_GT(g.t_to, 220);
  EXPECT_NEAR(g.rate, 0.004, 1e-5);
  series(0.2, -0.004, 1200, t, z);  // released at 0.2: enters |z| <= 0.05 at t = ln(4)/0.004 = 347
  const GrowthRate in = lateralGrowthRate(t, z, 100, 0.05);
  EXPECT_GT(in.t_from, 340);
  EXPECT_LT(in.t_from, 352);
  EXPECT_NEAR(in.rate, -0.004, 1e-6);
  series(0.02, -0.01, 600, t, z);  // decays below z_min = 0.002 at t = ln(10)/0.01 = 230: the window ends there
  const GrowthRate floor = lateralGrowthRate(t, z, 100, 0.05, 0.002);
  EXPECT_LE(floor.t_to, 232);
  EXPECT_NEAR(floor.rate, -0.01, 1e-5);
  EXPECT_THROW(lateralGrowthRate(t, z, 100, 0.05, 0.06), std::invalid_argument);
  series(0.02, -0.002, 600, t, z, 0.01);  // 1 % scatter: a standard error that shows it
  const GrowthRate n = lateralGrowthRate(t, z, 100, 0.05);
  EXPECT_NEAR(n.rate, -0.002, 5 * n.rate_err);
  EXPECT_GT(n.rate_err, 1e-6);
}

TEST(LateralGrowthRate, RefusesOscillationsAndShortWindows) {
  std::vector<double> t, z;
  for (int i = 0; i < 200; ++i) t.push_back(2.0 * i), z.push_back(0.02 * std::cos(0.05 * i));
  EXPECT_THROW(lateralGrowthRate(t, z, 0, 0.05), std::runtime_error);  // crosses the centre
  series(0.04, 0.01, 600, t, z);
  EXPECT_THROW(lateralGrowthRate(t, z, 100, 0.05), std::runtime_error);  // beyond z_max within 2 outputs
  EXPECT_THROW(lateralGrowthRate(t, z, 1000, 0.05), std::runtime_error);  // nothing after t_from
  EXPECT_THROW(lateralGrowthRate({0, 1}, {0.1}, 0, 0.05), std::invalid_argument);
  // A slow spiral (a pair near the centreline): it decays through the noise
  // floor and comes back out on the other side. The stretch before the floor
  // is no rate, however many points it has.
  t.clear(), z.clear();
  for (int i = 0; i <= 400; ++i) t.push_back(2.0 * i), z.push_back(0.02 * std::exp(-0.002 * 2 * i) * std::cos(2 * M_PI * 2 * i / 1000));
  EXPECT_THROW(lateralGrowthRate(t, z, 200, 0.05, 0.002), std::runtime_error);
  // Too short a window: 0.02 e^{-0.01 t} leaves 0.002 at t = 230, 30 t_ad after t_from = 200.
  series(0.02, -0.01, 600, t, z);
  EXPECT_THROW(lateralGrowthRate(t, z, 200, 0.05, 0.002, 100), std::runtime_error);
  EXPECT_NO_THROW(lateralGrowthRate(t, z, 100, 0.05, 0.002, 100));
}

// A spiral: the envelope's rate from the extrema, whatever the phase.
TEST(EnvelopeGrowthRate, RecoversTheEnvelopeOfASpiral) {
  for (double lambda : {-0.001, 0.0005}) {
    std::vector<double> t, z;
    for (int i = 0; i <= 1500; ++i)
      t.push_back(2.0 * i), z.push_back(0.02 * std::exp(lambda * 2 * i) * std::cos(2 * M_PI * 2 * i / 1000 + 0.3));
    const GrowthRate g = envelopeGrowthRate(t, z, 200, 0.002);
    // extrema of e^{λt} cos(ωt + φ) lie where tan(ωt + φ) = λ/ω: equally spaced, so their envelope is exact
    EXPECT_NEAR(g.rate, lambda, 2e-6) << lambda;
    EXPECT_GE(g.points, 5);
    EXPECT_THROW(envelopeGrowthRate(t, z, 2500, 0.002), std::runtime_error);  // one extremum left
  }
}

// The spiral fitted whole: λ and ω of e^{λt} cos(ωt + φ) to 1 % (the fits'
// floor in the issue) from 200 t_ad on, for a decaying and a growing mode,
// and for a growing one that leaves the linear regime (|z| > 0.05) after about
// one swing, where the envelope has too few extrema. Measurement noise of
// 2·10⁻⁴ (the runs' output jitter is ~10⁻⁵ h) is added to show the fit
// tolerates it; the quoted error must cover the true value.
TEST(SpiralGrowthRate, RecoversRateAndFrequencyOfASpiral) {
  const double omega = 2 * M_PI / 1000;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 2e-4);
  for (double lambda : {-0.001, -0.0004, 0.0005, 0.0015}) {
    std::vector<double> t, z;
    for (int i = 0; i <= 1000; ++i)
      t.push_back(2.0 * i), z.push_back(0.02 * std::exp(lambda * 2 * i) * std::cos(omega * 2 * i + 0.3) + noise(rng));
    double w = 0;
    const GrowthRate g = spiralGrowthRate(t, z, 200, 0.05, &w);
    EXPECT_NEAR(g.rate, lambda, 0.01 * std::fabs(lambda)) << lambda;
    EXPECT_NEAR(w, omega, 0.01 * omega) << lambda;
    EXPECT_LE(std::fabs(g.rate - lambda), 4 * g.rate_err) << lambda;
    EXPECT_GE(g.t_from, 200);
  }
  {
    // Growing, then saturating off the centre as it leaves the linear regime
    // (the pair at La = 24): one extremum after 200 t_ad, so no envelope.
    const double lambda = 0.0015;
    std::vector<double> t, z;
    for (int i = 0; i <= 1000; ++i) {
      const double ti = std::min(2.0 * i, 900.0);
      t.push_back(2.0 * i), z.push_back(0.02 * std::exp(lambda * ti) * std::cos(omega * ti + 0.3) + noise(rng));
    }
    const GrowthRate g = spiralGrowthRate(t, z, 200, 0.05);
    EXPECT_NEAR(g.rate, lambda, 0.01 * lambda);
    EXPECT_LT(g.t_to, 900);  // the window ends where |z| first exceeds 0.05
    EXPECT_THROW(envelopeGrowthRate(t, z, 200, 0.002), std::runtime_error);
  }
  // Less than half a period in the window: no frequency, no rate.
  std::vector<double> t, z;
  for (int i = 0; i <= 100; ++i) t.push_back(2.0 * i), z.push_back(0.02 * std::cos(omega * 2 * i));
  EXPECT_THROW(spiralGrowthRate(t, z, 0, 0.05), std::runtime_error);
}

// λ(La) = 0.0005 (La - 21.3): the root from a line through two runs either
// side, with an error that follows from the rates' errors.
TEST(RateZero, FindsTheRootInsideTheBracket) {
  const std::vector<double> la = {15, 17, 18, 20, 22, 25, 36};
  std::vector<double> rate, err;
  for (double L : la) rate.push_back(0.0005 * (L - 21.3)), err.push_back(1e-5);
  const RateZero z = rateZero(la, rate, err);
  EXPECT_TRUE(z.bracketed);
  EXPECT_EQ(z.below, 20);
  EXPECT_EQ(z.above, 22);
  EXPECT_EQ(z.points, 4);  // 18, 20 | 22, 25
  EXPECT_NEAR(z.value, 21.3, 1e-9);
  // Error: the root moves by δλ / slope for an error δλ at the bracket: 1e-5 / 5e-4 = 0.02.
  EXPECT_GT(z.err, 0.005);
  EXPECT_LT(z.err, 0.03);
  // A curved λ(La) (quadratic far away) is fitted only near the bracket.
  for (std::size_t i = 0; i < la.size(); ++i) rate[i] = 0.0005 * (la[i] - 21.3) + 2e-5 * std::pow(la[i] - 21.3, 2) * (la[i] > 30);
  EXPECT_NEAR(rateZero(la, rate, err).value, 21.3, 1e-9);
}

TEST(RateZero, FlagsAnExtrapolationAndAMixedOrder) {
  const std::vector<double> la = {15, 17, 18}, err = {1e-5, 1e-5, 1e-5};
  const RateZero z = rateZero(la, {-0.003, -0.002, -0.0015}, err);
  EXPECT_FALSE(z.bracketed);
  EXPECT_NEAR(z.value, 21.0, 0.1);  // the straight line's zero, extrapolated: slope 0.0005, through (17, -0.002)
  EXPECT_FALSE(rateZero({15, 17, 18}, {-0.001, 0.001, -0.001}, err).bracketed);  // not one sign change
  EXPECT_THROW(rateZero({18, 18}, {-0.001, 0.001}, {1e-5, 1e-5}), std::invalid_argument);
  EXPECT_THROW(rateZero({17, 18}, {-0.001, 0.001}, {0, 1e-5}), std::invalid_argument);
}

}  // namespace

// The summary over synthetic run records (lib/analysis/critical_summary.hpp):
// single capsules with λ = 4.4e-4 (La - 21.5), pairs with λ = 8e-4 (La - 18.7)
// on their half lateral distance, one failed run reported and left out.
#include "analysis/critical_summary.hpp"

#include <filesystem>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

softpair::run::RunRecord rateRun(const fs::path& root, const std::string& name, double la, bool pair, double lambda) {
  softpair::run::RunRecord r;
  r.name = name;
  r.dir = (root / name).string();
  fs::create_directories(r.dir);
  r.status = "finished";
  r.scene.kind = softpair::scene::Kind::Duct;
  r.scene.box = {35, 10, 5};  // h = 2.5a
  r.scene.a = 8;
  for (int c = 0; c < (pair ? 2 : 1); ++c) {
    softpair::scene::CapsuleSpec s;
    s.softness = la;
    s.position = {pair ? (c ? -1.5 : 1.5) : 0.0, 0.0, c ? -0.05 : 0.05};
    r.scene.capsules.push_back(s);
    std::map<std::string, std::vector<double>> col;
    for (double t = 0; t <= 800; t += 2) {
      col["time"].push_back(t);
      col["z"].push_back((c ? -0.05 : 0.05) * std::exp(lambda * t));
    }
    r.capsules.push_back(col);
  }
  return r;
}

double after(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) throw std::runtime_error("no " + key);
  const auto v = json.find("\"value\": ", at);
  return std::stod(json.substr(v + 9));
}

TEST(CriticalLaSummary, FindsTheZeroPerKindAndJudgesThePaper) {
  const fs::path root = fs::temp_directory_path() / ("softpair_critical_" + std::to_string(::getpid()));
  std::vector<softpair::run::RunRecord> runs;
  for (double la : {18.0, 20.0, 21.0, 22.0, 23.0, 26.0})
    runs.push_back(rateRun(root, "la" + std::to_string(int(la)), la, false, 4.4e-4 * (la - 21.5)));
  for (double la : {17.0, 18.0, 19.0, 20.0})
    runs.push_back(rateRun(root, "pair_la" + std::to_string(int(la)), la, true, 8e-4 * (la - 18.7)));
  runs.push_back(rateRun(root, "la24", 24, false, 0.001));
  runs.back().failure = "capsule 0: element 3 is inverted at step 100";
  runs.back().status = "failed";
  const auto s = summariseCriticalLa(runs);
  fs::remove_all(root);
  EXPECT_EQ(s.fitted, 10);
  EXPECT_EQ(s.failed, 1);
  ASSERT_TRUE(s.have_zero && s.have_zero_pair);
  EXPECT_TRUE(s.zero.bracketed);
  EXPECT_EQ(s.zero.below, 21);
  EXPECT_EQ(s.zero.above, 22);
  EXPECT_NEAR(s.zero.value, 21.5, 1e-3);  // exact exponentials: the rates to round-off
  EXPECT_NEAR(s.zero_pair.value, 18.7, 1e-3);
  EXPECT_NEAR(after(s.json, "critical_La"), 21.5, 1e-3);
  EXPECT_NEAR(after(s.json, "critical_La_pair"), 18.7, 1e-3);
  // 21.5 against 18 and 18.7 against 15: both more than 1 apart.
  EXPECT_EQ(s.json.find("\"agrees\": true"), std::string::npos);
  EXPECT_NE(s.json.find("\"note\": \"failed: capsule 0: element 3"), std::string::npos);
  // rates.dat: one line per fitted run in its block.
  EXPECT_NE(s.table.find("# critical La, pairs"), std::string::npos);
  EXPECT_NE(s.table.find("\n19 0.00024"), std::string::npos) << s.table;
}


// A summary built while the pair rows are still running keeps the pairs'
// claim in its statements (the report's table), judged not evaluated.
TEST(CriticalLaSummary, StatesThePairClaimBeforeAnyPairRunHasEnded) {
  const fs::path root = fs::temp_directory_path() / ("softpair_critical_nopair_" + std::to_string(::getpid()));
  std::vector<softpair::run::RunRecord> runs;
  for (double la : {20.0, 21.0, 22.0, 23.0})
    runs.push_back(rateRun(root, "la" + std::to_string(int(la)), la, false, 4.4e-4 * (la - 21.5)));
  const auto s = summariseCriticalLa(runs);
  fs::remove_all(root);
  EXPECT_TRUE(s.have_zero);
  EXPECT_FALSE(s.have_zero_pair);
  const auto at = s.json.find("\"claim\": \"pair critical La");
  ASSERT_NE(at, std::string::npos) << s.json;
  EXPECT_NE(s.json.find("not evaluated: no runs of this kind yet", at), std::string::npos) << s.json;
  EXPECT_NE(s.json.find("\"evaluated\": false", at), std::string::npos);
}

}  // namespace
