#pragma once
// The map of pair trajectory types over starts and softness (paper §4.2,
// Figs. 7-8) and the paper's statements about it, as numbers. Pure
// functions on classified outcomes (analysis/pair_trajectory.hpp).
#include <array>
#include <map>
#include <string>
#include <vector>

#include "analysis/pair_trajectory.hpp"

namespace softpair::analysis {

struct DuctPairOutcome {
  std::string name;
  double la = 0, dx0_a = 0, z0_lead_h = 0, z0_lag_h = 0;  // the start
  double a = 0;                                          // resolution (lattice spacings per radius)
  double mach = 0;                                       // the run's Mach number (a resolution variant too)
  // The settle criterion the run stopped by (PairCriteria): runs of one start
  // under different criteria are not resolution variants of each other.
  double settle_speed_a = PairCriteria{}.settle_speed_a, settle_window = PairCriteria{}.settle_window;
  bool failed = false;                                   // a guard stopped the run (its type is then as far as it got)
  PairClass c;
};

constexpr int kPairTypes = 7;  // PairType values, Undecided first
inline int index(PairType t) { return int(t); }

// One panel of Fig. 7: a Laplace number and a starting distance.
struct PairMapCell {
  double la = 0, dx0_a = 0, a = 0;
  int runs = 0, decided = 0, captures = 0, stable = 0, partially_stable = 0, failed = 0;
  std::array<int, kPairTypes> by_type{};
  double capture_fraction = 0;  // captures / decided
};

// Per Laplace number over its panels.
struct PairMapLa {
  double la = 0;
  int runs = 0, decided = 0, captures = 0, swap_capture = 0, pass_capture = 0, partially_stable = 0;
  int captures_opposite_sides = 0;  // captures started with z0_lead * z0_lag < 0
  double opposite_side_fraction = 0;  // of the captures
  // Mirror symmetry in z0_lag: starts (z0_lead, z0_lag) and (z0_lead, -z0_lag),
  // z0_lag != 0, both decided; how many end alike (both captured or both scattered).
  int mirror_pairs = 0, mirror_alike = 0;
  double mirror_symmetry = 0;
};

// A line of Fig. 8: La, dx0 and z0_lead fixed, z0_lag varied.
struct PairMapLine {
  double la = 0, dx0_a = 0, z0_lead_h = 0, a = 0;
  int runs = 0, stable = 0, partially_stable = 0;
  double stable_dx_min_a = 0, stable_dx_max_a = 0;    // |dx_eq| over the stable captures
  double partial_dx_min_a = 0, partial_dx_max_a = 0;  // |dx| over the partially stable ones' last windows
};

// The same start at several resolutions: does its type hold at the finest?
struct PairConvergence {
  double la = 0, dx0_a = 0, z0_lead_h = 0, z0_lag_h = 0;
  double settle_speed_a = 0, settle_window = 0;  // the criterion its runs share
  std::vector<double> a, mach;         // ascending a; at one a, descending Mach (the finer last)
  std::vector<std::string> names;
  std::vector<PairType> type;
  std::vector<PairStability> stability;
  bool type_kept = true;               // every resolution's type equals the finest one's
  bool stability_kept = true;
  // The same over the map resolution and finer only (the tier's own check;
  // coarser runs chart where the method fails). False without a finer run.
  bool type_kept_from_map = true;
  bool has_finer = false;
  // Every run at the map's resolution and finer is decided: a finer run still
  // undecided at its bound (a pair still separating or migrating laterally,
  // PairClass::reason) has no type to keep or lose, so a start with one is
  // not judged: left out of with_finer and kept_type_from_map, counted in
  // PairMapStatements::undecided_finer.
  bool judged = true;
};

struct PairMapStatements {
  std::vector<PairMapCell> cells;  // ascending (a, La, dx0)
  std::vector<PairMapLa> la;       // ascending La, at the map resolution map_a
  std::vector<PairMapLine> lines;  // ascending (a, La, dx0, z0_lead)
  std::vector<PairConvergence> convergence;  // starts run at more than one resolution (per settle criterion)
  int undecided = 0;
  // The paper's trends (§4.2), each La at its map resolution. A trend
  // compares like with like: only the starts decided in every panel it
  // compares (a map still being run, or one with failed runs, is judged on
  // the starts all its compared panels share; a complete map on all). The
  // *_starts counts say how many starts each trend stands on (0: it has
  // nothing to compare, and its bool stays true but means nothing).
  bool capture_falls_with_la = true;    // for each dx0: capture fraction non-increasing in La
  bool capture_falls_with_dx0 = true;   // for each La: non-increasing in dx0
  bool new_types_fall_with_la = true;   // swap & capture + pass & capture counts non-increasing in La
  bool partially_stable_only_below_100 = true;  // none at La >= 100, some below
  bool symmetry_grows_as_la_falls = true;       // mirror symmetry non-increasing in La
  int la_trend_starts = 0;      // (dx0, start) pairs compared across two or more La
  int dx0_trend_starts = 0;     // (La, start) pairs compared across two or more dx0
  int new_types_starts = 0;     // (dx0, start) decided at every La (the new types' counts)
  int symmetry_mirror_pairs = 0;  // mirror pairs decided at every La
  // The compared numbers, for the summary's text: per dx0 the La -> capture
  // fraction over the common starts (and their count); per La the new types'
  // count and the mirror symmetry over theirs.
  struct Compared {
    double group = 0;                        // dx0 (La trend) or La (dx0 trend)
    int starts = 0;
    std::vector<std::pair<double, double>> values;  // (La or dx0, fraction)
  };
  std::vector<Compared> la_trend, dx0_trend;
  std::vector<std::pair<double, int>> new_types_common;     // La -> swap & capture + pass & capture
  std::vector<std::pair<double, double>> symmetry_common;   // La -> share of mirror pairs alike
  double map_a = 0;                      // that resolution (the most runs over all La)
  // Each La's map resolution: its own most common a (ties: the finer). Fig. 7
  // runs La = 1 at a = 12, where La = 10 and 100 run at a = 8.
  std::map<long long, double> map_a_by_la;  // key: llround(La * 1e6)
  double mapA(double la) const;
  int kept_type = 0, kept_stability = 0; // of the convergence starts
  int with_finer = 0, kept_type_from_map = 0;  // judged starts with a run finer than the map's; of them, type kept
  int undecided_finer = 0;                      // starts with a finer run not judged (PairConvergence::judged)
};

PairMapStatements summarisePairMap(const std::vector<DuctPairOutcome>& outcomes);

}  // namespace softpair::analysis
