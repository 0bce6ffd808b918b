#pragma once
// Post-processing of the pair-dynamics sets (paper §4.3-4.5, Figs. 9-19):
// pair runs (two capsules) and single-capsule runs of the rectangular duct,
// each pair's equilibria, attraction time, frequency, damping and focusing
// times (analysis/pair_dynamics.hpp) beside the single capsule released at
// the leading capsule's z0 and La, in summary.json and one table
// (dynamics.dat) ordered by the parameter the figure varies; each run's
// pair.dat (pairs) or lateral.dat (singles) for the time plots.
#include <string>
#include <vector>

#include "analysis/pair_dynamics.hpp"
#include "run/run_record.hpp"

namespace softpair::analysis {

enum class PairVary { La, Z0, Dx0 };
PairVary parsePairVary(const std::string& s);  // "La", "z0" or "dx0"; throws naming the value
// Which of the paper's statements the set judges: those of the parameter it
// varies (sets A, C, D), or set B's one claim about weaker confinement.
enum class PairClaimSet { Varied, Confinement };
PairClaimSet parsePairClaimSet(const std::string& s);  // "varied" or "confinement"; throws naming the value

struct PairDynamicsSummary {
  std::string json, table;
  int pairs = 0, singles = 0, stable = 0, failed = 0;
};

PairDynamicsSummary summarisePairDynamics(const std::vector<run::RunRecord>& runs, PairVary vary,
                                          const PairDynamicsOptions& opt = {},
                                          PairClaimSet claim_set = PairClaimSet::Varied);

}  // namespace softpair::analysis
