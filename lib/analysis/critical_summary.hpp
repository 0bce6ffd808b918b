#pragma once
// Post-processing of a critical-La set (paper §4.3, issue 17): single
// capsules, and pairs on opposite sides, released a little off the
// centreline of the rectangular duct at several La; each run's lateral growth
// rate λ (analysis/critical.hpp) of z (single) or of the half lateral
// distance (z_lead - z_lag)/2 (pair), and per kind the La where λ = 0, against
// the paper's La_cr ≈ 18 (single) and ≈ 15 (pairs at χ = 0.4). Writes each
// run's lateral.dat (t/t_ad, z/h); returns summary.json and rates.dat.
#include <string>
#include <vector>

#include "analysis/critical.hpp"
#include "run/run_record.hpp"

namespace softpair::analysis {

struct CriticalLaOptions {
  double t_from = 50;   // t_ad: the release transient (the capsule deforms, the lift builds up) is left out
  double t_from_pair = 200;  // t_ad: a pair's axial attraction too (its first dx minimum at 60-170 t_ad in set A)
  double z_max_h = 0.05;  // h: the linear regime (below the off-centre equilibria of La <= 36, 0.17h at La = 36)
  double z_min_h = 0.002;  // h: the noise floor (set A's centreline pairs wander through zero at ~1e-3 h)
  double min_span = 100;   // t_ad: a shorter window is no rate (a slow mode's e-folding takes 500 t_ad near La_cr)
  int per_side = 2;     // runs each side of the sign change in the root's fit
  double paper_la_cr = 18, paper_la_cr_pair = 15;  // the paper's values (§4.3)
  double agree_within = 1;  // agreement within the paper's own La spacing at the transition (17, 18)
};

struct CriticalLaSummary {
  std::string json, table;
  RateZero zero, zero_pair;
  bool have_zero = false, have_zero_pair = false;
  int fitted = 0, failed = 0;
};

CriticalLaSummary summariseCriticalLa(const std::vector<run::RunRecord>& runs, const CriticalLaOptions& opt = {});

}  // namespace softpair::analysis
