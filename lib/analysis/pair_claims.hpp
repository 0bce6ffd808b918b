#pragma once
// The paper's statements about how pairs settle (§4.3-4.5, issue 17 item 3),
// each as our number against the paper's, with the rule that judges it. Pure
// functions on the per-pair results of one set (analysis/pair_dynamics.hpp):
// set A varies La, set C dx0, set D z0; set B (chi = 0.2) tests one claim.
#include <string>
#include <vector>

#include "analysis/pair_dynamics.hpp"

namespace softpair::analysis {

struct PairSetRow {
  double la = 0, dx0_a = 0, z0_lead_h = 0, z0_lag_h = 0;
  PairDynamics d;
  bool has_single = false;
  double single_z_eq_h = 0;  // the single capsule released at (La, z0_lead)
};
struct SingleRow {
  double la = 0, z0_h = 0, z_eq_h = 0;
  bool settled = true;  // met its settle rule before its bound
};
struct PaperClaim {
  std::string claim, paper, ours, rule;
  bool agrees = false;
  bool evaluated = true;  // false: the set lacks the runs it needs (ours says which)
};

// A capsule (or pair) is on the centreline when |z_eq| < this (h).
constexpr double kCentrelineTolH = 0.05;

std::vector<PaperClaim> claimsAgainstLa(const std::vector<PairSetRow>& pairs, const std::vector<SingleRow>& singles);
std::vector<PaperClaim> claimsAgainstDx0(const std::vector<PairSetRow>& pairs);
std::vector<PaperClaim> claimsAgainstZ0(const std::vector<PairSetRow>& pairs);
// Set B (Fig. 11): at chi = 0.2 every pair settles off-centre (both capsules,
// on opposite sides) as a stable pair, and the single capsule off-centre too.
std::vector<PaperClaim> claimsAtWeakConfinement(const std::vector<PairSetRow>& pairs, const std::vector<SingleRow>& singles);

// Spearman's rank correlation of y against x (ties get their mean rank); NaN for fewer than 3 points.
double rankCorrelation(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace softpair::analysis
