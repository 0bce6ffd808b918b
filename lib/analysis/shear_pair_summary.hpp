#pragma once
// Post-processing of a set of shear-pair runs (Fig. 2): each run's trajectory
// (trajectory.dat in its directory, for gnuplot), its classification against
// the paper's transition, the Skalak/neo-Hookean comparison and the distance
// to the digitised Doddi & Bagchi (2008) curve, all in one summary.json.
#include <string>
#include <vector>

#include "analysis/shear_pair.hpp"
#include "run/run_record.hpp"

namespace softpair::analysis {

// Centroid series of capsules 0 and 1 of a run (positions in a from the box centre).
PairTrajectory pairTrajectory(const run::RunRecord& r);

// The outcome the paper reports (§3.1): passing for Re_p <= 0.375, reversing
// for Re_p >= 0.575 (the transition lies in between); Undecided in between.
PairOutcome expectedOutcome(double re_p);

struct ShearPairReference {
  std::string csv;             // digitised y_c/(2a) against gamma_dot t (capsule starting at z > 0)
  std::string run;             // the run compared with it ("" = none)
  double strain_max = 26;      // compare over gamma_dot t <= this (the digitised range)
};

struct ShearPairSummary {
  std::string json;
  bool all_expected = false;  // every run classified as the paper reports
};

// Writes <run dir>/trajectory.dat for every run (and lateral.dat for the
// reference run); returns the summary (the caller writes it).
ShearPairSummary summariseShearPairs(const std::vector<run::RunRecord>& runs, const ShearPairReference& ref);

// Speed against accuracy: every run's wall time and node updates, and the RMS
// distance of its lateral trajectory z_c/a (capsule starting at z > 0) from
// the reference run's over their common strain range; also against the
// digitised curve when given.
struct SpeedAccuracy {
  std::string json;
  std::string table;  // gnuplot: blocks fp64, fp32, fp64 corrected, fp32 corrected (meshes at a - delta): a, wall s, error, error vs digitised
};
SpeedAccuracy summariseSpeedAccuracy(const std::vector<run::RunRecord>& runs, const std::string& reference_run,
                                     const ShearPairReference& digitised);

}  // namespace softpair::analysis
