#pragma once
// Post-processing of a set of square-duct migration runs (paper §3.2, Fig. 4,
// and the Re_c = 100 stability map): each run's cross-section trajectory
// (trajectory.dat in its directory, for gnuplot), its lateral equilibrium by
// the run's own stop criterion (analysis/migration.hpp), its type and
// distance to its symmetry line, and the paper's claims checked across runs,
// all in one summary.json. Failed runs (a guard stopped them) are reported
// with their reason and step, not skipped.
#include <string>
#include <vector>

#include "analysis/migration.hpp"
#include "run/run_record.hpp"

namespace softpair::analysis {

// Capsule 0's centroid in units of the duct half-width w (square duct: w = h)
// against t / t_ad. Throws for a run that is not a duct with one capsule.
CrossSectionTrajectory crossSectionTrajectory(const run::RunRecord& r);

// The equilibrium criterion a run used ([run] stop_window, stop_speed, the
// latter converted from a to w per t_ad), or its defaults if it ran without.
EquilibriumCriterion runCriterion(const run::RunRecord& r);

struct DuctMigrationOptions {
  double line_tol = 0.02;          // w: an equilibrium on a symmetry line lies within this (issue 13)
  std::string reference_run;       // speed-accuracy: errors against this run's equilibrium ("" = none)
  // A run that has not reached a line counts as heading for one when its
  // angular drift (fitAngularDrift) follows the leading symmetric mode over
  // the tail: line fit R^2 >= min_r2 and the halves' A within mode_tolerance
  // of the whole tail's (an off-line equilibrium slows the drift before it:
  // A falls by 30 % or more in the test's example).
  double min_r2 = 0.99, mode_tolerance = 0.1;
};

struct DuctMigrationSummary {
  std::string json;
  std::string table;  // reference run given: one gnuplot block per precision (fp64 first), a row per run (columns in its header)
  int reached = 0, on_line = 0, failed = 0, towards_line = 0;
};

// Writes <run dir>/trajectory.dat for every run; returns the summary.
DuctMigrationSummary summariseDuctMigration(const std::vector<run::RunRecord>& runs, const DuctMigrationOptions& opt);

}  // namespace softpair::analysis
