// The pair trajectory classifier (lib/analysis/pair_trajectory.hpp) on
// synthetic trajectories of every type of the paper's Table 3, with known
// answers, and on undecided ones.
#include "analysis/pair_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

using namespace softpair::analysis;

namespace {

constexpr double kPi = 3.141592653589793;

// Duct of the paper's pair runs in units of a: L = 35a, h = 2.5a.
PairCriteria criteria() {
  PairCriteria c;
  c.box_length_a = 35;
  c.h_over_a = 2.5;
  return c;
}

// A pair with the leading capsule at x = t (moving with the flow) and the
// lagging one dx(t) behind it; lateral positions z(t) / h.
PairSeries pair(std::function<double(double)> dx, std::function<double(double)> z_lead,
                std::function<double(double)> z_lag, double t_end, double dt = 1.0) {
  PairSeries s;
  for (double t = 0; t <= t_end + 1e-9; t += dt) {
    s.t.push_back(t);
    s.x_lead_a.push_back(t);
    s.x_lag_a.push_back(t - dx(t));
    s.z_lead_h.push_back(z_lead(t));
    s.z_lag_h.push_back(z_lag(t));
  }
  return s;
}

// A smooth step from a to b around t0 with width w.
double step(double t, double t0, double w, double a, double b) { return a + (b - a) * 0.5 * (1 + std::tanh((t - t0) / w)); }
// Damped approach to e with an oscillation: e + A exp(-t/T) cos(2 pi t / P).
double damped(double t, double e, double A, double T, double P) { return e + A * std::exp(-t / T) * std::cos(2 * kPi * t / P); }

}  // namespace

TEST(PairTrajectory, ScatterWhenTheLeaderRunsAway) {
  // Leading capsule nearer the centre (0.1h) than the lagging one (0.4h):
  // dx grows at 0.05 a per t_ad and reaches 10a at t = 140.
  const auto s = pair([](double t) { return 3 + 0.05 * t; }, [](double) { return 0.1; }, [](double) { return 0.4; }, 400);
  const auto r = classifyPair(s, criteria(), false);
  EXPECT_EQ(r.type, PairType::Scatter);
  EXPECT_TRUE(r.decided);
  EXPECT_NEAR(r.t_decided, 140, 1.0);
  EXPECT_LT(r.t_pass, 0);
  EXPECT_LT(r.t_swap, 0);
  EXPECT_EQ(r.stability, PairStability::None);
  EXPECT_FALSE(r.approached);
  EXPECT_NEAR(r.dx_max_a, 10, 0.06);
  // decided as soon as the distance is reached: the same on the series cut there
  const auto cut = pair([](double t) { return 3 + 0.05 * t; }, [](double) { return 0.1; }, [](double) { return 0.4; }, 141);
  EXPECT_EQ(classifyPair(cut, criteria(), false).type, PairType::Scatter);
}

TEST(PairTrajectory, SwapAndScatter) {
  // The lagging capsule near the centre (-0.1h) approaches the leader at
  // 0.4h; around t = 40 they exchange their distances from the centre
  // (lagging to -0.45h, leading to 0.15h); the leader, now faster, leaves.
  auto dx = [](double t) { return t < 40 ? 3 - 0.04 * t : 1.4 + 0.06 * (t - 40); };
  const auto s = pair(dx, [](double t) { return step(t, 40, 5, 0.4, 0.15); },
                      [](double t) { return step(t, 40, 5, -0.1, -0.45); }, 400);
  const auto r = classifyPair(s, criteria(), false);
  EXPECT_EQ(r.type, PairType::SwapScatter);
  EXPECT_TRUE(r.decided);
  EXPECT_GT(r.t_swap, 30);
  EXPECT_LT(r.t_swap, 50);
  EXPECT_NEAR(r.t_scatter, 40 + (10 - 1.4) / 0.06, 1.0);
}

TEST(PairTrajectory, PassAndScatter) {
  // The lagging capsule near the centre overtakes (dx through 0 at t = 60)
  // and moves away ahead of the former leader.
  const auto s = pair([](double t) { return 3 - 0.05 * t; }, [](double) { return 0.4; }, [](double) { return 0.05; }, 400);
  const auto r = classifyPair(s, criteria(), false);
  EXPECT_EQ(r.type, PairType::PassScatter);
  EXPECT_NEAR(r.t_pass, 61, 1.0);  // first output with dx < -0.05a
  EXPECT_NEAR(r.t_scatter, 260, 1.0);
  EXPECT_LT(r.dx_end_a, -9.9);
}

TEST(PairTrajectory, StableCaptureWithADampedOscillation) {
  // dx = 3a + 1a e^{-t/50} cos(2 pi t / 30): its step falls below 1e-3 a per
  // t_ad near t* = 50 ln(2 pi / (30 * 1e-3)) = 267; decided one window later.
  const auto s = pair([](double t) { return damped(t, 3, 1, 50, 30); }, [](double t) { return damped(t, 0.25, 0.05, 50, 30); },
                      [](double t) { return damped(t, -0.25, -0.05, 50, 30); }, 800);
  const auto r = classifyPair(s, criteria(), false);
  EXPECT_EQ(r.type, PairType::Capture);
  EXPECT_EQ(r.stability, PairStability::Stable);
  EXPECT_TRUE(r.decided);
  EXPECT_GT(r.t_settled, 200);
  EXPECT_LT(r.t_settled, 280);
  EXPECT_NEAR(r.t_decided, r.t_settled + 100, 1.0);
  EXPECT_NEAR(r.dx_eq_a, 3, 2e-3);
  EXPECT_NEAR(r.z_lead_eq_h, 0.25, 1e-3);
  EXPECT_NEAR(r.z_lag_eq_h, -0.25, 1e-3);
  // Before the window is complete it is not yet decided.
  const auto early = pair([](double t) { return damped(t, 3, 1, 50, 30); },
                          [](double t) { return damped(t, 0.25, 0.05, 50, 30); },
                          [](double t) { return damped(t, -0.25, -0.05, 50, 30); }, 300);
  const auto e = classifyPair(early, criteria(), false);
  EXPECT_EQ(e.type, PairType::Undecided);
  EXPECT_FALSE(e.decided);
}

TEST(PairTrajectory, CaptureAfterMigratingInFromFartherOutIsNoSwap) {
  // The lagging capsule starts farther out (-0.5h) than the leader (0.2h)
  // and migrates in to -0.25h while the leader goes out to 0.25h: the order
  // of their distances changes, but from the lagging capsule farther out,
  // which is lateral migration, not the swap of Table 3.
  const auto s = pair([](double t) { return damped(t, 3.2, 0.5, 40, 25); }, [](double t) { return step(t, 30, 10, 0.2, 0.25); },
                      [](double t) { return step(t, 30, 10, -0.5, -0.25); }, 800);
  const auto r = classifyPair(s, criteria(), false);
  EXPECT_EQ(r.type, PairType::Capture);
  EXPECT_EQ(r.stability, PairStability::Stable);
  EXPECT_LT(r.t_swap, 0);
}

TEST(PairTrajectory, SwapAndCapture) {
  // Lagging at -0.1h (nearer the centre), leading at 0.35h; they swap
  // (lagging -0.3h, leading 0.15h) and the lagging capsule then follows at 2.8a.
  auto dx = [](double t) { return t < 40 ? 3 - 0.03 * t : damped(t - 40, 2.8, -1.0, 40, 25); };
  const auto s = pair(dx, [](double t) { return step(t, 40, 5, 0.35, 0.15); },
                      [](double t) { return step(t, 40, 5, -0.1, -0.3); }, 800);
  const auto r = classifyPair(s, criteria(), false);
  EXPECT_EQ(r.type, PairType::SwapCapture);
  EXPECT_EQ(r.stability, PairStability::Stable);
  EXPECT_GT(r.t_swap, 30);
  EXPECT_LT(r.t_swap, 50);
  EXPECT_NEAR(r.dx_eq_a, 2.8, 5e-3);
  EXPECT_TRUE(r.approached);
  EXPECT_NEAR(r.dx_min_a, 1.8, 0.01);  // 3a - 0.03 * 40 = 1.8a at the swap
}

TEST(PairTrajectory, PassAndCapture) {
  // The lagging capsule overtakes (dx through 0 at t = 60) and the former
  // leader follows it at 2.5a: the distance ends negative.
  auto dx = [](double t) { return t < 70 ? 3 - 0.05 * t : damped(t - 70, -2.5, 2.0, 40, 30); };
  const auto s = pair(dx, [](double t) { return step(t, 60, 10, 0.4, 0.2); },
                      [](double t) { return step(t, 60, 10, 0.05, 0.3); }, 900);
  const auto r = classifyPair(s, criteria(), false);
  EXPECT_EQ(r.type, PairType::PassCapture);
  EXPECT_EQ(r.stability, PairStability::Stable);
  EXPECT_NEAR(r.t_pass, 61, 1.0);
  EXPECT_NEAR(r.dx_eq_a, -2.5, 5e-3);
}

TEST(PairTrajectory, SettlingApartBeyondTheInteractionRangeIsAScatter) {
  // Both capsules migrate to the centreline while the leader draws away from
  // 3a to 7.5a, then they move at one speed: settled, but 3h apart, beyond
  // the interaction range (2h = 5a): scattered, frozen apart. The same
  // drift stopping at 4.5a (1.8h) is a stable capture.
  for (const double end : {7.5, 4.5}) {
    auto dx = [end](double t) { return step(t, 80, 20, 3, end); };
    const auto s = pair(dx, [](double t) { return step(t, 60, 20, 0.2, 0.0); },
                        [](double t) { return step(t, 60, 20, -0.5, 0.0); }, 600);
    const auto r = classifyPair(s, criteria(), false);
    EXPECT_TRUE(r.decided) << end;
    EXPECT_NEAR(r.dx_eq_a, end, 5e-3);  // the tanh tail still creeps (below settle_speed) in the window
    EXPECT_FALSE(r.approached);
    if (end > 5) {
      EXPECT_EQ(r.type, PairType::Scatter);
      EXPECT_EQ(r.stability, PairStability::None);
      EXPECT_TRUE(r.frozen_apart);
      EXPECT_LT(r.t_scatter, 0);  // never reached the scatter distance
    } else {
      EXPECT_EQ(r.type, PairType::Capture);
      EXPECT_EQ(r.stability, PairStability::Stable);
      EXPECT_FALSE(r.frozen_apart);
    }
  }
  // A range above the scatter distance is refused by name.
  auto c = criteria();
  c.interaction_range_h = 5;  // 12.5a > 10a
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(PairTrajectory, PartiallyStableOnlyAtTheEnd) {
  // A persistent oscillation 3a +- 0.4a (period 40): bounded, never settled.
  auto dx = [](double t) { return 3 + 0.4 * std::sin(2 * kPi * t / 40); };
  const auto s = pair(dx, [](double t) { return 0.1 + 0.02 * std::sin(2 * kPi * t / 40); },
                      [](double t) { return -0.1 + 0.02 * std::sin(2 * kPi * t / 40); }, 1000);
  const auto running = classifyPair(s, criteria(), false);
  EXPECT_EQ(running.type, PairType::Undecided);
  EXPECT_FALSE(running.decided);
  const auto r = classifyPair(s, criteria(), true);
  EXPECT_EQ(r.type, PairType::Capture);
  EXPECT_EQ(r.stability, PairStability::PartiallyStable);
  EXPECT_TRUE(r.decided);
  EXPECT_NEAR(r.tail_dx_min_a, 2.6, 0.01);
  EXPECT_NEAR(r.tail_dx_max_a, 3.4, 0.01);
  // the last window [900, 1000] holds 2.5 periods: its mean is
  // 3 + 0.4 (40 / 2 pi) (cos 45 pi - cos 50 pi) / 100 = 3 - 0.0509
  EXPECT_NEAR(r.tail_dx_mean_a, 3 - 0.8 * 40 / (2 * kPi) / 100, 2e-3);
}

TEST(PairTrajectory, StableWhenStillRingingDownAtTheEnd) {
  // A damped ring about 2.95a (period 140, e-folding 300 t_ad, as the La = 100
  // map pairs): at 1000 t_ad its amplitude is 0.036a, its speed 1.6e-3 a per
  // t_ad, so the speed rule has not settled it; it converges all the same.
  auto ring = [](double t, double e, double A) { return damped(t, e, A, 300, 140); };
  const auto s = pair([&](double t) { return ring(t, 2.95, 1.0); }, [&](double t) { return ring(t, 0.287, 0.05); },
                      [&](double t) { return ring(t, -0.287, -0.05); }, 1000);
  EXPECT_FALSE(classifyPair(s, criteria(), false).decided);  // not settled by speed
  const auto r = classifyPair(s, criteria(), true);
  EXPECT_EQ(r.type, PairType::Capture);
  EXPECT_EQ(r.stability, PairStability::Stable);
  EXPECT_TRUE(r.converging);
  EXPECT_NEAR(r.dx_eq_a, 2.95, 0.005);
  EXPECT_NEAR(r.converge_gamma, 1.0 / 300, 0.1 / 300);
  EXPECT_NEAR(r.z_lead_eq_h, 0.287, 0.01);
  EXPECT_NEAR(r.z_lag_eq_h, -0.287, 0.01);
}

TEST(PairTrajectory, ConstantUpToTheLatticeJitterIsStable) {
  // Fig. 9's La = 36 pair at 2000 t_ad: 2.631a with a jitter of +-0.0015a
  // every few outputs (faster than the speed rule's 1e-4 a per t_ad between
  // outputs 2 t_ad apart allows), z constant to 1e-4 h.
  PairCriteria crit = criteria();
  crit.settle_speed_a = 1e-4, crit.settle_window = 200;
  auto jitter = [](double t) { return 0.0015 * std::sin(2 * kPi * t / 7.3); };
  const auto s = pair([&](double t) { return 2.631 + jitter(t); }, [&](double t) { return 0.1867 + 0.04 * jitter(t); },
                      [&](double t) { return -0.1881 - 0.04 * jitter(t); }, 2000, 2.0);
  EXPECT_FALSE(classifyPair(s, crit, false).decided);
  const auto r = classifyPair(s, crit, true);
  EXPECT_EQ(r.stability, PairStability::Stable);
  EXPECT_TRUE(r.converging);
  EXPECT_NEAR(r.dx_eq_a, 2.631, 5e-4);
  // The same with a slow lateral drift of 0.004a over the window's 500 t_ad on
  // top: still within the band; with 0.008a it is not (Fig. 9's La = 20 pair
  // drifts 0.006a towards the centreline: partially stable).
  for (double drift_a : {0.004, 0.008}) {
    const auto d = pair([&](double t) { return 2.631 + jitter(t); },
                        [&](double t) { return 0.1867 - drift_a / 2.5 * t / 500; }, [&](double) { return -0.1881; }, 2000, 2.0);
    EXPECT_EQ(classifyPair(d, crit, true).stability,
              drift_a < 0.005 ? PairStability::Stable : PairStability::PartiallyStable) << drift_a;
  }
}

TEST(PairTrajectory, TheConvergeWindowScalesWithTheDuctsTime) {
  // One damped ring in units of h/U_max (period 130 h/U, e-folding 200 h/U,
  // 800 h/U long, about 1.2h): chi = 0.4 (h = 2.5a, L = 35a) and chi = 0.2
  // (Fig. 11: h = 5a, L = 70a, scatter distance 20a) must classify alike.
  // Its last 200 h/U hold three extrema (at 650, 715 and 780 h/U): judged on
  // the window alone it is partially stable; on its last four extrema, stable.
  for (double h_over_a : {2.5, 5.0}) {
    PairCriteria crit = criteria();
    crit.h_over_a = h_over_a;
    crit.box_length_a = 14 * h_over_a;
    crit.scatter_distance_a = 4 * h_over_a;
    const double hu = h_over_a;  // t_ad per h/U_max
    // Fig. 9 and 11's settle rule, 1e-4 a per t_ad (over 80 h/U): the ring's
    // final speed, 7e-4 a per t_ad, is above it.
    crit.settle_speed_a = 1e-4, crit.settle_window = 80 * hu;
    EXPECT_DOUBLE_EQ(crit.convergeWindow(), 200 * hu);
    auto z = [&](double t) { return 0.35 + 0.02 * std::exp(-t / (200 * hu)); };
    const auto s = pair([&](double t) { return damped(t, 1.2 * h_over_a, 0.8 * h_over_a, 200 * hu, 130 * hu); }, z,
                        [&](double t) { return -z(t); }, 800 * hu, 2.0);
    const auto r = classifyPair(s, crit, true);
    EXPECT_EQ(r.type, PairType::Capture) << h_over_a;
    EXPECT_EQ(r.stability, PairStability::Stable) << h_over_a << ": " << r.reason;
    EXPECT_TRUE(r.converging);
    EXPECT_NEAR(r.dx_eq_a, 1.2 * h_over_a, 0.01 * h_over_a);
    EXPECT_NEAR(r.converge_gamma * hu, 1.0 / 200, 0.1 / 200);
    // judged from the fourth-last extremum, near 585 h/U (decay shifts it by 2)
    EXPECT_NEAR(r.converge_span / hu, 800 - 585, 5) << r.reason;
    crit.converge_window_max_factor = 1;
    const auto window_only = classifyPair(s, crit, true);
    EXPECT_EQ(window_only.stability, PairStability::PartiallyStable) << window_only.reason;
    // An undamped ring as slow: four extrema, but no decay.
    crit.converge_window_max_factor = 3;
    const auto ringing = pair([&](double t) { return 1.2 * h_over_a + 0.1 * h_over_a * std::cos(2 * kPi * t / (130 * hu)); },
                              z, [&](double t) { return -z(t); }, 800 * hu, 2.0);
    EXPECT_EQ(classifyPair(ringing, crit, true).stability, PairStability::PartiallyStable);
  }
  PairCriteria bad = criteria();
  bad.converge_window_hu = 0;
  const auto s = pair([](double) { return 3; }, [](double) { return 0.2; }, [](double) { return -0.2; }, 10);
  EXPECT_THROW(classifyPair(s, bad, true), std::invalid_argument);
}

TEST(PairTrajectory, BoundedButNotConvergingStaysPartiallyStable) {
  const auto crit = criteria();
  auto z = [](double) { return 0.0; };
  // A growing ring, a slow wander (fewer than four extrema in the window) and
  // a ring that decays too slowly to halve over the window (e-folding 1000 t_ad).
  const auto growing = pair([](double t) { return 3 + 0.05 * std::exp(t / 800) * std::sin(2 * kPi * t / 140); }, z, z, 1000);
  const auto wander = pair([](double t) { return 3 + 0.3 * std::sin(2 * kPi * t / 700); }, z, z, 1000);
  const auto slow = pair([](double t) { return damped(t, 3, 0.5, 1000, 140); }, z, z, 1000);
  for (const auto* s : {&growing, &wander, &slow}) {
    const auto r = classifyPair(*s, crit, true);
    EXPECT_EQ(r.type, PairType::Capture);
    EXPECT_EQ(r.stability, PairStability::PartiallyStable) << r.reason;
    EXPECT_FALSE(r.converging);
  }
}

TEST(PairTrajectory, StillMigratingLaterallyAtTheEndIsUndecided) {
  // The La = 100 map start with both capsules on the centreline (fig07
  // README, session 24): the pair rings about 2.95a and leaves the unstable
  // centreline late, z_lead -> +0.29h and z_lag -> -0.29h around 1700 t_ad,
  // when its 2000 t_ad bound comes. Bounded, not settled, not converging, but
  // its lateral positions still move: undecided, not partially stable.
  auto ring = [](double t) { return 2.95 + 0.15 * std::sin(2 * kPi * t / 140); };
  auto leave = [](double t) { return step(t, 1700, 60, 0.0, 0.29); };
  const auto s = pair(ring, leave, [&](double t) { return -leave(t); }, 2000, 2.0);
  const auto r = classifyPair(s, criteria(), true);
  EXPECT_EQ(r.type, PairType::Undecided) << r.reason;
  EXPECT_EQ(r.stability, PairStability::None);
  EXPECT_FALSE(r.decided);
  EXPECT_NEAR(r.tail_z_range_h, 0.29, 0.01);  // over the last 500 t_ad: the whole departure
  EXPECT_NE(r.reason.find("migrating laterally"), std::string::npos) << r.reason;
  // The same ring with the capsules laterally still, up to a wobble of the
  // La = 10 map's partially stable pairs (0.017h), or a drift inside the band
  // (0.04h over the window): partially stable; a drift of 0.06h is not.
  for (double dz : {0.017, 0.04, 0.06}) {
    auto z = [&](double t) { return 0.01 + dz * std::max(0.0, t - 1500) / 500; };
    const auto d = pair(ring, z, [&](double t) { return -z(t); }, 2000, 2.0);
    const auto q = classifyPair(d, criteria(), true);
    EXPECT_NEAR(q.tail_z_range_h, dz, 1e-9) << dz;
    if (dz < 0.05) {
      EXPECT_EQ(q.type, PairType::Capture) << dz << ": " << q.reason;
      EXPECT_EQ(q.stability, PairStability::PartiallyStable) << dz;
      EXPECT_TRUE(q.decided);
    } else {
      EXPECT_EQ(q.type, PairType::Undecided) << dz << ": " << q.reason;
      EXPECT_FALSE(q.decided);
    }
  }
  // A running simulation is not judged by it (only the end is).
  EXPECT_FALSE(classifyPair(s, criteria(), false).decided);
  PairCriteria bad = criteria();
  bad.partial_lateral_band_h = 0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(PairTrajectory, UndecidedWhileStillSeparatingOrTooShort) {
  // Slowly separating within the interaction range (2h = 5a; 0.0015 a per
  // t_ad, 4.5a at t = 1000): it may scatter yet.
  const auto s = pair([](double t) { return 3 + 0.0015 * t; }, [](double) { return 0.2; }, [](double) { return 0.3; }, 1000);
  const auto r = classifyPair(s, criteria(), true);
  EXPECT_EQ(r.type, PairType::Undecided);
  EXPECT_FALSE(r.decided);
  EXPECT_NEAR(r.tail_dx_slope, 0.0015, 1e-6);
  // The same beyond the range over the whole last window (0.004 a per t_ad,
  // 6.6-7a; the La = 100 same-side map starts at 9.6-9.96a): scattered, as a
  // pair frozen apart there.
  const auto far = pair([](double t) { return 3 + 0.004 * t; }, [](double) { return 0.2; }, [](double) { return 0.3; }, 1000);
  const auto f = classifyPair(far, criteria(), true);
  EXPECT_EQ(f.type, PairType::Scatter) << f.reason;
  EXPECT_TRUE(f.decided);
  EXPECT_TRUE(f.frozen_apart);
  EXPECT_FALSE(classifyPair(far, criteria(), false).decided);  // a running simulation goes on
  // Shorter than one settle window: nothing to say, even at the end.
  const auto shorty = pair([](double t) { return 3 + 0.4 * std::sin(t); }, [](double) { return 0.2; }, [](double) { return -0.2; }, 50);
  EXPECT_EQ(classifyPair(shorty, criteria(), true).type, PairType::Undecided);
}

TEST(PairTrajectory, ClosingInBeyondTheInteractionRangeIsUndecided) {
  // The La = 10 map's centreline pairs (fig07 README, session 28): the
  // leader draws away from 3a to 7a while both capsules reach the
  // centreline, then the lagging one closes in at v a per t_ad, at 6.5a at
  // the 1000 t_ad bound, beyond the interaction range (2h = 5a) over the
  // whole last window. Rows' criterion: settle_speed 1e-4 a per t_ad over
  // 200 t_ad (the La <= 10 rows).
  auto c = criteria();
  c.settle_speed_a = 1e-4;
  c.settle_window = 200;
  auto closing = [](double v) {
    return pair([v](double t) { return step(t, 80, 20, 3, 7) - v * std::max(0.0, t - 200); },
                [](double t) { return step(t, 60, 20, 0.2, 0.0); }, [](double t) { return step(t, 60, 20, -0.5, 0.0); },
                1000, 2.0);
  };
  for (const double v : {5e-4, 5e-5}) {
    const auto s = closing(v);
    const auto end = classifyPair(s, c, true);
    EXPECT_NEAR(end.tail_dx_slope, -v, 1e-9) << v;
    if (v > c.settle_speed_a) {
      // Closing in faster than the settle speed: it may yet be captured;
      // a running simulation closing in is not decided either.
      EXPECT_EQ(end.type, PairType::Undecided) << end.reason;
      EXPECT_FALSE(end.decided);
      EXPECT_TRUE(end.closing_in);
      EXPECT_FALSE(end.frozen_apart);
      EXPECT_NEAR(end.tail_dx_min_a, 7 - v * 800, 1e-6);
      EXPECT_FALSE(classifyPair(s, c, false).decided);
    } else {
      // Closing in below the settle speed: settled apart, frozen apart (a
      // scatter), as before; decided by the speed rule, so also while running.
      EXPECT_EQ(end.type, PairType::Scatter) << end.reason;
      EXPECT_TRUE(end.frozen_apart);
      EXPECT_FALSE(end.closing_in);
      EXPECT_TRUE(classifyPair(s, c, false).decided);
    }
  }
  // The same 5e-4 a per t_ad at the La = 100 rows' settle speed (1e-3 over
  // 100 t_ad) is settled apart: the threshold is the row's settle speed.
  const auto stiff = classifyPair(closing(5e-4), criteria(), true);
  EXPECT_EQ(stiff.type, PairType::Scatter) << stiff.reason;
  EXPECT_TRUE(stiff.frozen_apart);
  EXPECT_FALSE(stiff.closing_in);
}

TEST(PairTrajectory, CountsDistancesThroughTheNearestImage) {
  EXPECT_DOUBLE_EQ(nearestImage(34, 35), -1);
  EXPECT_DOUBLE_EQ(nearestImage(-18, 35), 17);
  EXPECT_DOUBLE_EQ(nearestImage(3, 35), 3);
  // The lagging capsule's coordinate one period behind (x_lead - x_lag =
  // 38a): the pair starts 3a apart, and a pass is still a pass.
  auto s = pair([](double t) { return 3 - 0.05 * t; }, [](double) { return 0.4; }, [](double) { return 0.05; }, 400);
  for (auto& x : s.x_lag_a) x -= 35;
  const auto r = classifyPair(s, criteria(), false);
  EXPECT_NEAR(r.dx0_a, 3, 1e-12);
  EXPECT_EQ(r.type, PairType::PassScatter);
  EXPECT_NEAR(r.t_pass, 61, 1.0);
}

TEST(PairTrajectory, RejectsBadInput) {
  auto s = pair([](double) { return 3; }, [](double) { return 0.2; }, [](double) { return -0.2; }, 10);
  PairCriteria c = criteria();
  c.box_length_a = 0;
  EXPECT_THROW(classifyPair(s, c, false), std::invalid_argument);
  c = criteria();
  c.scatter_distance_a = 20;  // beyond L/2 = 17.5
  EXPECT_THROW(classifyPair(s, c, false), std::invalid_argument);
  c = criteria();
  c.h_over_a = 0;
  EXPECT_THROW(classifyPair(s, c, false), std::invalid_argument);
  auto bad = s;
  bad.z_lag_h.pop_back();
  EXPECT_THROW(classifyPair(bad, criteria(), false), std::invalid_argument);
  auto behind = pair([](double) { return -3; }, [](double) { return 0.2; }, [](double) { return -0.2; }, 10);
  EXPECT_THROW(classifyPair(behind, criteria(), false), std::invalid_argument);
  auto back = s;
  back.t[3] = back.t[2];
  EXPECT_THROW(classifyPair(back, criteria(), false), std::invalid_argument);
}
