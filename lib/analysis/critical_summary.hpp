#pragma once
// Post-processing of a critical-La set (paper §4.3, issue 17): single
// capsules released a little off the centreline of the rectangular duct at
// several La, each run's lateral growth rate λ (analysis/critical.hpp) and the
// La where λ = 0, against the paper's La_cr ≈ 18. Writes each run's
// lateral.dat (t/t_ad, z/h); returns summary.json and rates.dat.
#include <string>
#include <vector>

#include "analysis/critical.hpp"
#include "run/run_record.hpp"

namespace softpair::analysis {

struct CriticalLaOptions {
  double t_from = 50;   // t_ad: the release transient (the capsule deforms, the lift builds up) is left out
  double z_max_h = 0.05;  // h: the linear regime (below the off-centre equilibria of La <= 36, 0.17h at La = 36)
  int per_side = 2;     // runs each side of the sign change in the root's fit
  double paper_la_cr = 18, agree_within = 1;  // the paper's value; agreement within its own La spacing there (17, 18)
};

struct CriticalLaSummary {
  std::string json, table;
  RateZero zero;
  int fitted = 0, failed = 0;
};

CriticalLaSummary summariseCriticalLa(const std::vector<run::RunRecord>& runs, const CriticalLaOptions& opt = {});

}  // namespace softpair::analysis
