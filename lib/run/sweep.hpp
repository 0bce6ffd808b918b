#pragma once
// Sweeps: one figure's run table, run to completion. A sweep file (TOML, the
// format in reproductions/README.md) names a scene, tiers (name -> overrides)
// and a run table (rows: a name and its overrides, listed or generated as a
// cartesian product of axes), plus the post-processing commands. runSweep
// looks at each row's run directory and acts on what it finds there:
//   finished     reused, nothing run
//   failed       reported with its reason, not run again
//   interrupted  resumed (softpair run --resume), from its checkpoint
//   missing      started
// A run directory whose recorded scene text or overrides differ from the row's
// (tier + row overrides, compared key by key, the last setting of a key wins)
// is moved aside to OUT/.stale/<name> and started again, so changing a tier or
// a row re-runs exactly the runs it changes (a row --only leaves out is not
// touched: it stays where it is, reported stale). Runs are child processes of the
// same executable, `jobs` at a time (one OpenMP thread each when jobs > 1).
// Each run is locked (OUT/.locks/NAME.lock) while it is planned and while it
// runs, so a sweep, a scheduler's tasks (--task) and a second sweep never run
// or move the same run twice: a run locked elsewhere is left alone.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "run/slurm.hpp"

namespace softpair::run {

struct SweepRow {
  std::string name;                    // the run directory's name
  std::vector<std::string> overrides;  // section.key=value, applied after the tier's
  // The scene the row starts from: the sweep's `scene`, or one of its
  // `[scenes]` chosen by a `scene=NAME` field among the row's overrides
  // (a figure whose runs need two scenes: pairs and single capsules).
  std::string scene_path, scene_text;
};

struct SweepSpec {
  std::string path, dir;                 // the sweep file and its folder (absolute)
  std::string scene_path, scene_text;    // the scene every row starts from unless it names another
  std::map<std::string, std::pair<std::string, std::string>> scenes;  // [scenes] name -> (path, text)
  std::vector<std::pair<std::string, std::vector<std::string>>> tiers;  // sorted by name
  // [tier_rows] tier = [[pattern, override, ...], ...]: in that tier, rows
  // whose names match the shell pattern get these overrides after their own
  // (a resolution some rows need at one tier: Fig. 7's La = 1 runs at a = 12).
  std::map<std::string, std::vector<std::pair<std::string, std::vector<std::string>>>> tier_rows;
  std::string default_tier;              // --tier when none is given
  std::string results;                   // --out default: results/<tier> (absolute; empty: none)
  std::vector<SweepRow> rows;            // product rows first (first axis outermost), then `rows`, then `table`
  std::vector<std::string> analyse;      // arguments of `softpair analyse` (before --out and the run dirs)
  std::vector<std::string> plot;         // a command run in the output folder after the analysis
  // [post] with_failed = true: post-process when every run has ended, failed
  // ones included (a stability map, a figure where some settings blow up);
  // the analysis reports their reasons. Default false: failures skip it.
  bool post_with_failed = false;
  const std::vector<std::string>& tier(const std::string& name) const;  // throws naming the tier
};

// Reads and checks a sweep file: an unknown key, a wrong type, a duplicate or
// unsafe run name, a missing scene or table is a one-line std::invalid_argument
// naming the file and the key.
SweepSpec loadSweep(const std::string& path);

struct SweepOptions {
  std::string tier;                // empty: the file's default_tier
  std::string out;                 // empty: results/<tier>
  int jobs = 1;                    // runs side by side
  double checkpoint_seconds = 300; // passed to every run
  bool list = false;               // only print each row's state and overrides
  // --only P[,P...]: start or resume only the rows whose names match one of
  // these shell patterns (fnmatch); the others are read, not run.
  std::vector<std::string> only;
  bool post = true;                // run the analysis and the plot when every run is finished
  // --task NAME: run exactly this row, as one task of a scheduler's job
  // array: no folder lock, no sweep_status.json, no post-processing.
  std::string task;
  // --submit slurm: plan as usual, then submit the runs to start or resume as
  // one Slurm job array (run/slurm.hpp) instead of running them here.
  std::string submit;
  SlurmOptions slurm;
  std::string executable = "/proc/self/exe";
};

// Exit status: 0 every run finished (and post-processing done), or the
// submission made, or the task's run is running elsewhere; 2 bad input;
// 3 some runs failed (post-processing skipped); 4 interrupted (SIGINT/SIGTERM:
// forwarded to the runs, which checkpoint); 1 a run crashed or the
// post-processing failed. Progress goes to stderr; OUT/sweep_status.json holds
// every run's state.
int runSweep(const SweepSpec& spec, const SweepOptions& options);

// Async-signal-safe: asks a running runSweep to stop its runs and return.
void requestSweepStop();

// Two override lists set the same keys to the same values (last setting wins).
bool sameOverrides(const std::vector<std::string>& a, const std::vector<std::string>& b);

}  // namespace softpair::run
