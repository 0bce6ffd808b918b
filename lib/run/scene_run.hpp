#pragma once
// Runs a scene: builds the lattice, the walls and the capsules from the
// derived values, steps the coupled system and writes the outputs:
//   OUT/series.h5       provenance attributes + /series/capsule<k> time series
//   OUT/capsule<k>.csv  the same series as text (unless RunOptions::csv is off)
//   OUT/scene.toml, OUT/overrides.txt, OUT/checkpoint.bin   (for --resume)
// Checkpoints: at the start, then at the first output step after every
// checkpoint_seconds of wall time, at the end and on an interrupt. Series rows
// reach series.h5 at checkpoints (and when the run ends or fails), so outputs
// cost no file-system work between them. series.h5 records `status`
// (finished | failed | interrupted; "interrupted" while running, so a killed
// run reads as resumable), `git_commits` and the time spent in outputs and
// checkpoints (cumulative over resumes, like wall_seconds_total).
// A run directory that already holds a series.h5 is refused (never clobbered);
// a resumed run truncates the series to the checkpoint and goes on, so the
// result is bit-identical to an uninterrupted run.
#include <csignal>
#include <functional>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace softpair::run {

struct RunSummary {
  long steps = 0;
  double wall_seconds = 0, mlups = 0;
  double output_seconds = 0, checkpoint_seconds = 0;  // this invocation's share of wall_seconds
  int checkpoints = 0;                                // written by this invocation
  std::string failure;       // empty unless the run was stopped by a failure
  bool interrupted = false;  // stopped by RunOptions::interrupt: a checkpoint was written, resumable
  std::string stop_reason;   // non-empty when the scene's stop rule ended the run (finished)
  bool already_finished = false;  // --resume of a finished run: nothing was done
};

struct RunOptions {
  std::vector<std::string> overrides;  // the --set list the scene was parsed with
  bool resume = false;                 // continue from OUT/checkpoint.bin
  double checkpoint_seconds = 300;     // wall time between checkpoints (0: at every output)
  bool csv = true;                     // write capsule<k>.csv (a resumed run keeps what the run began with)
  // Set (by a signal handler, say) to ask the run to write a checkpoint and
  // return at its next step; each run has its own (null: never).
  const volatile std::sig_atomic_t* interrupt = nullptr;
};

// The files a run directory holds besides the outputs: the scene as given
// and its overrides (what --resume re-reads), and the last checkpoint.
std::string sceneCopyPath(const std::string& out_dir);
std::string overridesPath(const std::string& out_dir);
std::string checkpointPath(const std::string& out_dir);
std::vector<std::string> readOverrides(const std::string& out_dir);
// What a checkpoint is keyed to: the scene text and its overrides.
std::uint64_t sceneHash(const std::string& source, const std::vector<std::string>& overrides);

// Lengthens an interrupted run to `new_end` (the scene's time unit: run.strain
// or run.advection_times): appends run.<unit>=new_end to its overrides and
// re-keys its checkpoint to them, so that --resume (or a sweep whose tier now
// says new_end) carries on from the checkpoint. Nothing before the old end
// depends on the end, so the series equals a run started with the longer
// bound. Refused, naming the reason and changing nothing, for a finished or
// failed run (finished runs keep no checkpoint: run again), a run without a
// checkpoint, one bounded by run.steps, a new end not beyond the old one, or
// one whose output cadence follows its length (set run.output_every).
void extendRun(const std::string& out_dir, double new_end);

// `progress(fraction, scene_time, mlups)` is called at every output.
RunSummary runScene(const scene::Scene& s, const scene::Derived& d, const std::string& out_dir,
                    const RunOptions& options = {}, const std::function<void(double, double, double)>& progress = {});

}  // namespace softpair::run
