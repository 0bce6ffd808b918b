#pragma once
// A figure's sweep on a Slurm cluster (reproductions/README.md, "On a
// cluster"): the runs a sweep would start or resume, submitted as one job
// array, one task per run. Each task runs `softpair sweep SWEEP --task NAME`
// in the same run directory a local sweep uses, so a later local sweep only
// post-processes. Slurm warns a task `signal_seconds` before its time limit
// (sbatch --signal=B:USR1@S); the task's script forwards SIGTERM to softpair,
// which checkpoints, and requeues the task, which resumes from the checkpoint.
#include <string>
#include <vector>

namespace softpair::run {

struct SlurmOptions {
  std::string time = "24:00:00";     // sbatch --time: minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS
  std::string partition;             // sbatch --partition (empty: the cluster's default)
  int threads = 1;                   // --cpus-per-task and OMP_NUM_THREADS of each run
  int signal_seconds = 300;          // warning before the time limit, time to write a checkpoint
  int max_parallel = 0;              // --array=...%N (0: no limit)
  std::vector<std::string> extra;    // further sbatch options, as given (--account=..., --qos=...)
  std::string sbatch = "sbatch";
};

struct SlurmArray {
  std::string job_name;              // softpair-<figure>-<tier>
  std::string executable;            // absolute path of softpair
  std::string sweep_path, tier, out; // absolute paths
  double checkpoint_seconds = 300;
  std::vector<std::string> names;    // one task per run, in table order
};

// Seconds in a Slurm time limit; std::invalid_argument naming the format otherwise.
long slurmSeconds(const std::string& time);

// Checks the options (threads, signal margin shorter than the limit, the
// time format); std::invalid_argument with a one-line reason.
void checkSlurmOptions(const SlurmOptions& o);

// The job-array batch script (bash with #SBATCH lines).
std::string slurmArrayScript(const SlurmArray& job, const SlurmOptions& o);

// Writes the script to `script_path`, submits it with sbatch --parsable and
// returns the job id; std::runtime_error with sbatch's message when it fails.
std::string submitSlurmArray(const std::string& script_path, const std::string& script, const SlurmOptions& o);

}  // namespace softpair::run
