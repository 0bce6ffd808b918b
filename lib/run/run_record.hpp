#pragma once
// Reads back a finished (or interrupted) run directory written by runScene:
// the scene with its overrides, the provenance attributes and every capsule's
// series. Post-processing (figures, checks) starts from here: it takes the
// values a run used from its own files — the stored scene text and overrides,
// and the derived numbers runScene recorded (tau, Mach, nodes) — so a later
// change of the scene parser or of derive() does not change old results. Runs
// written before those attributes existed fall back to re-deriving from the
// stored scene text and overrides.
#include <map>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace softpair::run {

struct RunRecord {
  std::string dir, name;  // name: the directory's last component
  scene::Scene scene;
  scene::Derived derived;
  std::string git_commit, build, failure;  // failure: empty unless the run stopped on one
  std::vector<std::string> git_commits;    // every build that contributed (git_commit: the last)
  std::string status;                      // finished | failed | interrupted (runStatus)
  std::string stop_reason;                 // [run] stop_when decided it ("" = ran its full length)
  double stopped_at_time = -1;             // scene time of that decision (-1: none)
  double threads = 0, wall_seconds = 0;    // wall_seconds: all invocations together
  double output_seconds = 0, checkpoint_seconds = 0;  // likewise (0 for runs that predate them)
  long steps = 0;
  std::vector<std::map<std::string, std::vector<double>>> capsules;  // columns of /series/capsule<k>
};

// Throws naming the directory and what is missing or unreadable.
RunRecord loadRunRecord(const std::string& dir);

// Capsule k's column `name`; throws naming the run directory when the
// capsule or the column is missing.
const std::vector<double>& seriesColumn(const RunRecord& r, std::size_t k, const std::string& name);

// The run's provenance as JSON members (no braces), for the figures'
// summaries: a, faces, nodes, tau, collision, precision, mach, steps,
// threads, wall_seconds, git_commit, build.
std::string provenanceJson(const RunRecord& r);

// A run directory's state from its own files: "missing" (no series.h5), or the
// series.h5 attribute `status`; for runs that predate it: "finished" when the
// legacy `done` marker exists, "failed" with a `failure` attribute, else
// "interrupted". `failure` receives the recorded reason (if any).
std::string runStatus(const std::string& dir, std::string* failure = nullptr);

}  // namespace softpair::run
