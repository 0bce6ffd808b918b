// The Fig. 7 map statements (lib/analysis/pair_map.hpp) on synthetic sets of
// classified outcomes with known counts.
#include "analysis/pair_map.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace softpair::analysis;

namespace {

DuctPairOutcome outcome(double la, double dx0, double zl, double zg, PairType t, PairStability st = PairStability::None,
                    double a = 6, double dx_eq = 3) {
  DuctPairOutcome o;
  o.name = "la" + std::to_string(la) + "_dx" + std::to_string(dx0) + "_" + std::to_string(zl) + "_" + std::to_string(zg);
  o.la = la, o.dx0_a = dx0, o.z0_lead_h = zl, o.z0_lag_h = zg, o.a = a;
  o.c.type = t;
  o.c.decided = t != PairType::Undecided;
  o.c.stability = isCapture(t) ? (st == PairStability::None ? PairStability::Stable : st) : PairStability::None;
  o.c.dx_eq_a = dx_eq;
  o.c.tail_dx_min_a = dx_eq - 0.4;
  o.c.tail_dx_max_a = dx_eq + 0.4;
  return o;
}

// La = 1: soft, symmetric in z0_lag, captures nearly everywhere; La = 100:
// captures only with the capsules on opposite sides.
std::vector<DuctPairOutcome> syntheticMap() {
  std::vector<DuctPairOutcome> v;
  const double zs[] = {-0.4, -0.2, 0.2, 0.4};
  for (double dx0 : {3.0, 5.0})
    for (double zg : zs) {
      // La = 1: all capture at dx0 = 3a; at 5a the |z0_lag| = 0.4 ones scatter (symmetric)
      const bool cap1 = dx0 == 3 || std::fabs(zg) < 0.3;
      v.push_back(outcome(1, dx0, 0.2, zg, cap1 ? (zg > 0 ? PairType::PassCapture : PairType::Capture) : PairType::Scatter,
                          zg == -0.2 ? PairStability::PartiallyStable : PairStability::Stable, 6, 2.5 + 0.25 * (zg + 0.4)));
      // La = 100: capture only for zg < 0 at dx0 = 3a; nothing at 5a
      const bool cap100 = dx0 == 3 && zg < 0;
      v.push_back(outcome(100, dx0, 0.2, zg, cap100 ? PairType::Capture : PairType::SwapScatter, PairStability::Stable, 6, 3.1));
    }
  return v;
}

}  // namespace

TEST(PairMap, CountsPanelsAndChecksThePapersTrends) {
  const auto s = summarisePairMap(syntheticMap());
  ASSERT_EQ(s.cells.size(), 4u);
  EXPECT_DOUBLE_EQ(s.map_a, 6);
  // cells ascending (a, La, dx0): (1, 3), (1, 5), (100, 3), (100, 5)
  EXPECT_DOUBLE_EQ(s.cells[0].capture_fraction, 1.0);
  EXPECT_DOUBLE_EQ(s.cells[1].capture_fraction, 0.5);
  EXPECT_DOUBLE_EQ(s.cells[2].capture_fraction, 0.5);
  EXPECT_DOUBLE_EQ(s.cells[3].capture_fraction, 0.0);
  EXPECT_EQ(s.cells[0].by_type[std::size_t(index(PairType::PassCapture))], 2);
  EXPECT_EQ(s.cells[0].partially_stable, 1);
  EXPECT_EQ(s.cells[0].failed, 0);
  EXPECT_TRUE(s.capture_falls_with_la);
  EXPECT_TRUE(s.capture_falls_with_dx0);
  ASSERT_EQ(s.la.size(), 2u);
  EXPECT_EQ(s.la[0].pass_capture, 3);  // zg = 0.2, 0.4 at dx0 = 3a; zg = 0.2 at 5a
  EXPECT_EQ(s.la[1].pass_capture + s.la[1].swap_capture, 0);
  EXPECT_TRUE(s.new_types_fall_with_la);
  EXPECT_TRUE(s.partially_stable_only_below_100);
  // La = 100 captures are all on opposite sides; La = 1 half of them (zg < 0: 4 of 6... see counts)
  EXPECT_DOUBLE_EQ(s.la[1].opposite_side_fraction, 1.0);
  EXPECT_NEAR(s.la[0].opposite_side_fraction, 3.0 / 6.0, 1e-12);
  // Mirror pairs (0.2, 0.4) x 2 panels = 4 per La: La = 1 all alike, La = 100 alike only at 5a.
  EXPECT_EQ(s.la[0].mirror_pairs, 4);
  EXPECT_DOUBLE_EQ(s.la[0].mirror_symmetry, 1.0);
  EXPECT_DOUBLE_EQ(s.la[1].mirror_symmetry, 0.5);
  EXPECT_TRUE(s.symmetry_grows_as_la_falls);
  // A complete map: every trend stands on all its starts.
  EXPECT_EQ(s.la_trend_starts, 8);   // 4 starts x 2 dx0, each at both La
  EXPECT_EQ(s.dx0_trend_starts, 8);  // 4 starts x 2 La, each at both dx0
  EXPECT_EQ(s.new_types_starts, 8);
  EXPECT_EQ(s.symmetry_mirror_pairs, 4);
  ASSERT_EQ(s.la_trend.size(), 2u);
  EXPECT_DOUBLE_EQ(s.la_trend[1].group, 5);
  ASSERT_EQ(s.la_trend[1].values.size(), 2u);
  EXPECT_DOUBLE_EQ(s.la_trend[1].values[0].second, 0.5);  // La = 1 at 5a
  EXPECT_DOUBLE_EQ(s.la_trend[1].values[1].second, 0.0);  // La = 100 at 5a
  // Fig. 8 line (La = 1, 3a, z0_lead = 0.2): partially stable one at zg = -0.2 (dx 2.55 +- 0.4).
  bool found = false;
  for (const auto& l : s.lines)
    if (l.la == 1 && l.dx0_a == 3) {
      found = true;
      EXPECT_EQ(l.partially_stable, 1);
      EXPECT_NEAR(l.partial_dx_min_a, 2.55 - 0.4, 1e-12);
      EXPECT_NEAR(l.partial_dx_max_a, 2.55 + 0.4, 1e-12);
      EXPECT_EQ(l.stable, 3);
      EXPECT_NEAR(l.stable_dx_min_a, 2.5, 1e-12);
      EXPECT_NEAR(l.stable_dx_max_a, 2.7, 1e-12);
    }
  EXPECT_TRUE(found);
  EXPECT_TRUE(s.convergence.empty());
}

TEST(PairMap, FlagsTrendsThatDoNotHold) {
  auto v = syntheticMap();
  // La = 100 at 5a captures everything now: more than La = 1 there, and more than at 3a.
  for (auto& o : v)
    if (o.la == 100 && o.dx0_a == 5) {
      o.c.type = PairType::SwapCapture;
      o.c.stability = PairStability::PartiallyStable;
    }
  const auto s = summarisePairMap(v);
  EXPECT_FALSE(s.capture_falls_with_la);
  EXPECT_FALSE(s.capture_falls_with_dx0);
  EXPECT_FALSE(s.new_types_fall_with_la);
  EXPECT_FALSE(s.partially_stable_only_below_100);
}

TEST(PairMap, JudgesAPartialMapOnTheStartsItsPanelsShare) {
  // A map still being run: La = 100 at 5a has one run so far, z0_lag = -0.2h,
  // a capture. Over all runs La = 100 would capture more than La = 1 at 5a
  // (1.0 against 0.5) and break the trend; over the one start both have, La = 1
  // captures too (1.0 against 1.0), and the trend holds.
  auto v = syntheticMap();
  std::vector<DuctPairOutcome> partial;
  for (const auto& o : v)
    if (!(o.la == 100 && o.dx0_a == 5 && o.z0_lag_h != -0.2)) partial.push_back(o);
  for (auto& o : partial)
    if (o.la == 100 && o.dx0_a == 5) o.c.type = PairType::Capture, o.c.stability = PairStability::Stable;
  const auto s = summarisePairMap(partial);
  EXPECT_TRUE(s.capture_falls_with_la);
  ASSERT_EQ(s.la_trend.size(), 2u);
  EXPECT_EQ(s.la_trend[0].starts, 4);  // 3a: all four at both La
  EXPECT_EQ(s.la_trend[1].starts, 1);  // 5a: the one start La = 100 has
  EXPECT_DOUBLE_EQ(s.la_trend[1].values[0].second, 1.0);
  EXPECT_DOUBLE_EQ(s.la_trend[1].values[1].second, 1.0);
  EXPECT_EQ(s.la_trend_starts, 5);
  // La = 100 over dx0: 3a's four starts against 5a's one; the common start (-0.2h) captures at both.
  EXPECT_EQ(s.dx0_trend_starts, 4 + 1);
  // The new types over the five (dx0, start)s both La have; the mirror pairs: (0.2, 0.4) at 3a only.
  EXPECT_EQ(s.new_types_starts, 5);
  EXPECT_EQ(s.symmetry_mirror_pairs, 2);
  // Fig. 8's lines count their runs, captures or not.
  for (const auto& l : s.lines) {
    if (l.la == 100 && l.dx0_a == 5) {
      EXPECT_EQ(l.runs, 1);
    }
  }
}

TEST(PairMap, ATrendWithNothingToCompareStandsOnNoStarts) {
  // One La only: no La trend, no new-types or symmetry comparison.
  std::vector<DuctPairOutcome> v;
  for (const auto& o : syntheticMap())
    if (o.la == 100) v.push_back(o);
  const auto s = summarisePairMap(v);
  EXPECT_EQ(s.la_trend_starts, 0);
  EXPECT_TRUE(s.la_trend.empty());
  EXPECT_EQ(s.new_types_starts, 0);
  EXPECT_EQ(s.symmetry_mirror_pairs, 0);
  EXPECT_EQ(s.dx0_trend_starts, 8 / 2);  // La = 100 at 3a and 5a: four starts each
  // La = 100 at 5a scatters everywhere, 3a captures half: one line per (La, dx0), its runs counted.
  ASSERT_EQ(s.lines.size(), 2u);
  EXPECT_EQ(s.lines[1].runs, 4);
  EXPECT_EQ(s.lines[1].stable, 0);
}

TEST(PairMap, ComparesTheSameStartAcrossResolutions) {
  auto v = syntheticMap();
  // Two starts also at a = 8: one keeps its type, one does not; a third keeps
  // its type but not its stability.
  v.push_back(outcome(1, 3, 0.2, -0.4, PairType::Capture, PairStability::Stable, 8));
  v.push_back(outcome(100, 3, 0.2, -0.2, PairType::SwapScatter, PairStability::None, 8));
  v.push_back(outcome(1, 3, 0.2, -0.2, PairType::Capture, PairStability::Stable, 8));
  const auto s = summarisePairMap(v);
  EXPECT_DOUBLE_EQ(s.map_a, 6);  // the resolution with the most runs
  ASSERT_EQ(s.convergence.size(), 3u);
  EXPECT_EQ(s.kept_type, 2);
  EXPECT_EQ(s.kept_stability, 1);
  for (const auto& c : s.convergence) {
    ASSERT_EQ(c.a.size(), 2u);
    EXPECT_DOUBLE_EQ(c.a[0], 6);
    EXPECT_DOUBLE_EQ(c.a[1], 8);
  }
  // the map statements stay those of a = 6
  EXPECT_EQ(s.la[0].runs, 8);
  // all three have a finer run than the map's a = 6; two keep the type from a = 6 up
  EXPECT_EQ(s.with_finer, 3);
  EXPECT_EQ(s.kept_type_from_map, 2);
  // a run coarser than the map's that changes type does not count against it
  auto w = syntheticMap();
  w.push_back(outcome(100, 3, 0.2, -0.4, PairType::Undecided, PairStability::None, 4));  // a coarse run failed
  w.push_back(outcome(100, 3, 0.2, -0.4, PairType::Capture, PairStability::Stable, 8));
  const auto t = summarisePairMap(w);
  ASSERT_EQ(t.convergence.size(), 1u);
  EXPECT_FALSE(t.convergence[0].type_kept);
  EXPECT_TRUE(t.convergence[0].type_kept_from_map);
  // a finer run still undecided at its bound (fig07's La = 100 (0.3h, +0.1h)
  // at a = 12, still migrating laterally at 1000 t_ad): its start is not
  // judged, neither kept nor lost, and counted apart
  auto u = syntheticMap();
  u.push_back(outcome(100, 3, 0.2, -0.4, PairType::Undecided, PairStability::None, 8));
  u.push_back(outcome(1, 3, 0.2, -0.4, PairType::Capture, PairStability::Stable, 8));
  const auto q = summarisePairMap(u);
  ASSERT_EQ(q.convergence.size(), 2u);
  EXPECT_EQ(q.with_finer, 1);
  EXPECT_EQ(q.kept_type_from_map, 1);
  EXPECT_EQ(q.undecided_finer, 1);
  int judged = 0;
  for (const auto& c : q.convergence) judged += c.judged;
  EXPECT_EQ(judged, 1);
  EXPECT_EQ(s.undecided_finer, 0);
}

TEST(PairMap, FailedRunsAreCountedApart) {
  auto v = syntheticMap();
  v[0].failed = true;  // a guard stopped it where it was: undecided
  v[0].c.type = PairType::Undecided;
  v[0].c.decided = false;
  v[0].c.stability = PairStability::None;
  const auto s = summarisePairMap(v);
  EXPECT_EQ(s.cells[0].failed, 1);
  EXPECT_EQ(s.cells[0].decided, 3);
  EXPECT_EQ(s.undecided, 1);
}

TEST(PairMap, TheMachNumberIsAResolutionVariantToo) {
  // the same start at a = 8, Ma 0.144 and Ma 0.1: two variants, the lower Mach the finer
  auto hi = outcome(10, 3, 0.2, -0.5, PairType::Capture, PairStability::Stable, 8);
  hi.mach = 0.144;
  auto lo = outcome(10, 3, 0.2, -0.5, PairType::Scatter, PairStability::None, 8);
  lo.mach = 0.1;
  const auto s = summarisePairMap({hi, lo});
  ASSERT_EQ(s.convergence.size(), 1u);
  ASSERT_EQ(s.convergence[0].mach.size(), 2u);
  EXPECT_DOUBLE_EQ(s.convergence[0].mach[0], 0.144);
  EXPECT_DOUBLE_EQ(s.convergence[0].mach[1], 0.1);
  EXPECT_FALSE(s.convergence[0].type_kept);
}

TEST(PairMap, ResolutionsAreComparedUnderOneSettleCriterion) {
  // One start at a = 8 and 12 by the loose criterion and at a = 10 and 12 by
  // the tight one (Fig. 7's La = 10 rows): two comparisons, not one with the
  // two a = 12 runs overwriting each other.
  auto loose8 = outcome(10, 3, 0.2, -0.1, PairType::Capture, PairStability::Stable, 8);
  auto loose12 = outcome(10, 3, 0.2, -0.1, PairType::Capture, PairStability::Stable, 12);
  auto tight10 = outcome(10, 3, 0.2, -0.1, PairType::Capture, PairStability::PartiallyStable, 10);
  auto tight12 = outcome(10, 3, 0.2, -0.1, PairType::Scatter, PairStability::None, 12);
  for (auto* o : {&tight10, &tight12}) o->settle_speed_a = 1e-4, o->settle_window = 200;
  const auto s = summarisePairMap({loose8, loose12, tight10, tight12});
  ASSERT_EQ(s.convergence.size(), 2u);
  int tight = 0;
  for (const auto& c : s.convergence) {
    ASSERT_EQ(c.a.size(), 2u);
    EXPECT_DOUBLE_EQ(c.a[1], 12);
    if (c.settle_speed_a == 1e-4) {
      ++tight;
      EXPECT_DOUBLE_EQ(c.settle_window, 200);
      EXPECT_DOUBLE_EQ(c.a[0], 10);
      EXPECT_FALSE(c.type_kept);
    } else {
      EXPECT_DOUBLE_EQ(c.settle_speed_a, PairCriteria{}.settle_speed_a);
      EXPECT_DOUBLE_EQ(c.a[0], 8);
      EXPECT_TRUE(c.type_kept);
      EXPECT_TRUE(c.stability_kept);
    }
  }
  EXPECT_EQ(tight, 1);
  EXPECT_EQ(s.kept_type, 1);
}

TEST(PairMap, EachLaAtItsOwnResolution) {
  // Fig. 7's default tier: La = 1 at a = 12 (8 runs), La = 100 at a = 8 (8
  // runs) plus two a = 12 convergence runs of La = 100. La = 1's map is its
  // a = 12 runs, La = 100's its a = 8 runs: every run at its La's map
  // resolution counts, the La = 100 a = 12 pair only as a convergence variant.
  std::vector<DuctPairOutcome> v;
  const double zs[] = {-0.4, -0.2, 0.2, 0.4};
  for (double dx0 : {3.0, 5.0})
    for (double zg : zs) {
      v.push_back(outcome(1, dx0, 0.2, zg, PairType::Capture, PairStability::Stable, 12, 2.6));
      v.push_back(outcome(100, dx0, 0.2, zg, zg < 0 ? PairType::Capture : PairType::Scatter, PairStability::Stable, 8, 3.0));
    }
  v.push_back(outcome(100, 3, 0.2, -0.4, PairType::Capture, PairStability::Stable, 12, 3.0));
  v.push_back(outcome(100, 3, 0.2, 0.4, PairType::Scatter, PairStability::None, 12));
  const auto s = summarisePairMap(v);
  EXPECT_DOUBLE_EQ(s.mapA(1), 12);
  EXPECT_DOUBLE_EQ(s.mapA(100), 8);
  ASSERT_EQ(s.la.size(), 2u);
  EXPECT_EQ(s.la[0].runs, 8);      // La = 1: all eight, at a = 12
  EXPECT_EQ(s.la[0].captures, 8);
  EXPECT_EQ(s.la[1].runs, 8);      // La = 100: the eight at a = 8, not the two at 12
  EXPECT_EQ(s.la[1].captures, 4);
  EXPECT_EQ(s.convergence.size(), 2u);
  EXPECT_EQ(s.kept_type, 2);
  EXPECT_EQ(s.with_finer, 2);          // both La = 100 starts have an a = 12 run above the map's a = 8
  EXPECT_EQ(s.kept_type_from_map, 2);
  EXPECT_TRUE(s.capture_falls_with_la);  // 1.0 at La = 1 (a = 12) against 0.5 at La = 100 (a = 8)
}
