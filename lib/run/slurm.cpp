#include "run/slurm.hpp"

#include <sys/wait.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>


namespace softpair::run {

namespace {

// A word for bash: single-quoted, a ' inside as '\''.
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::vector<long> numbers(const std::string& s, char sep, const std::string& whole) {
  std::vector<long> v;
  std::stringstream in(s);
  for (std::string p; std::getline(in, p, sep);) {
    if (p.empty() || p.size() > 6) throw std::invalid_argument("");
    for (char c : p)
      if (!std::isdigit(static_cast<unsigned char>(c))) throw std::invalid_argument("");
    v.push_back(std::stol(p));
  }
  if (v.empty() || v.size() > 3 || s.back() == sep) throw std::invalid_argument(whole);
  return v;
}

}  // namespace

long slurmSeconds(const std::string& time) {
  // sbatch(1): "minutes", "minutes:seconds", "hours:minutes:seconds",
  // "days-hours", "days-hours:minutes" and "days-hours:minutes:seconds".
  try {
    const auto dash = time.find('-');
    if (dash != std::string::npos) {
      const auto d = numbers(time.substr(0, dash), ':', time);
      const auto h = numbers(time.substr(dash + 1), ':', time);
      if (d.size() != 1) throw std::invalid_argument("");
      long s = d[0] * 86400 + h[0] * 3600;
      if (h.size() > 1) s += h[1] * 60;
      if (h.size() > 2) s += h[2];
      return s;
    }
    const auto p = numbers(time, ':', time);
    if (p.size() == 1) return p[0] * 60;
    if (p.size() == 2) return p[0] * 60 + p[1];
    return p[0] * 3600 + p[1] * 60 + p[2];
  } catch (const std::exception&) {
    throw std::invalid_argument("slurm time limit '" + time +
                                "': give minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS (sbatch --time)");
  }
}

void checkSlurmOptions(const SlurmOptions& o) {
  const long limit = slurmSeconds(o.time);
  if (limit <= 0) throw std::invalid_argument("slurm time limit '" + o.time + "' is zero");
  if (o.threads < 1) throw std::invalid_argument("slurm: --threads must be >= 1");
  if (o.max_parallel < 0) throw std::invalid_argument("slurm: --slurm-max-parallel must be >= 0");
  if (o.signal_seconds < 1 || o.signal_seconds >= limit)
    throw std::invalid_argument("slurm: the checkpoint warning (--slurm-signal " + std::to_string(o.signal_seconds) +
                                " s) must be at least 1 s and shorter than the time limit (" + std::to_string(limit) + " s)");
  for (const auto& e : o.extra)
    if (e.rfind("--", 0) != 0 || e.find('\n') != std::string::npos)
      throw std::invalid_argument("slurm: an extra sbatch option must be one --option[=value] (got '" + e + "')");
  for (const auto& s : {o.partition, o.time})
    for (char c : s)
      if (std::isspace(static_cast<unsigned char>(c))) throw std::invalid_argument("slurm: '" + s + "' holds a space");
}

std::string slurmArrayScript(const SlurmArray& job, const SlurmOptions& o) {
  checkSlurmOptions(o);
  if (job.names.empty()) throw std::invalid_argument("slurm: no runs to submit");
  const std::string logs = job.out + "/slurm";
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by softpair sweep --submit slurm: " << job.names.size() << " runs of " << job.sweep_path << " (tier "
    << job.tier << "),\n# one array task each, in " << job.out << ".\n"
    << "#SBATCH --job-name=" << job.job_name << "\n"
    << "#SBATCH --array=0-" << job.names.size() - 1;
  if (o.max_parallel > 0) s << '%' << o.max_parallel;
  s << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << o.threads << "\n"
    << "#SBATCH --time=" << o.time << "\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  // The warning goes to the batch shell (B:), which forwards it to softpair
  // as SIGTERM: the run checkpoints, and the shell requeues the task.
  s << "#SBATCH --signal=B:USR1@" << o.signal_seconds << "\n"
    << "#SBATCH --requeue\n"
    << "#SBATCH --open-mode=append\n"
    << "#SBATCH --output=" << logs << "/%A_%a.log\n";
  for (const auto& e : o.extra) s << "#SBATCH " << e << "\n";
  s << "set -u\nnames=(";
  for (std::size_t i = 0; i < job.names.size(); ++i) s << (i % 4 ? " " : "\n  ") << quote(job.names[i]);
  s << ")\n"
    << "name=${names[$SLURM_ARRAY_TASK_ID]}\n"
    << "export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-" << o.threads << "}\n"
    << "echo \"softpair task ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID} ($name): restart ${SLURM_RESTART_COUNT:-0}, "
       "$OMP_NUM_THREADS threads, $(date -u +%FT%TZ) on $(hostname)\"\n";
  char ckpt[64];
  std::snprintf(ckpt, sizeof ckpt, "%.17g", job.checkpoint_seconds);
  s << quote(job.executable) << " sweep " << quote(job.sweep_path) << " --tier " << quote(job.tier) << " --out "
    << quote(job.out) << " --task \"$name\" --checkpoint-seconds " << ckpt << " &\n"
    << "pid=$!\n"
    << "warned=0\n"
    << "trap 'warned=1; kill -TERM $pid' USR1\n"
    << "trap 'kill -TERM $pid' TERM   # scancel, or the limit reached without a warning: no requeue\n"
    << "wait $pid; rc=$?\n"
    << "while kill -0 $pid 2>/dev/null; do wait $pid; rc=$?; done\n"
    // Warned and not ended (finished 0, bad input 2, failed 3): requeue. Exit 4
    // is the checkpoint written; a softpair stopped before its handlers were
    // set (143) resumes from its last checkpoint or starts again.
    << "if [ $warned = 1 ] && [ $rc != 0 ] && [ $rc != 2 ] && [ $rc != 3 ]; then\n"
    << "  echo \"softpair task ($name): stopped at the time limit's warning (exit status $rc); requeued $(date -u +%FT%TZ)\"\n"
    << "  scontrol requeue \"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\"\n"
    << "  exit 0\n"
    << "fi\n"
    << "echo \"softpair task ($name): exit status $rc $(date -u +%FT%TZ)\"\n"
    << "exit $rc\n";
  return s.str();
}

std::string submitSlurmArray(const std::string& script_path, const std::string& script, const SlurmOptions& o) {
  namespace fs = std::filesystem;
  fs::create_directories(fs::path(script_path).parent_path());
  {
    std::ofstream f(script_path, std::ios::binary | std::ios::trunc);
    f << script;
    if (!f) throw std::runtime_error("cannot write " + script_path);
  }
  const std::string cmd = quote(o.sbatch) + " --parsable " + quote(script_path) + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot start " + o.sbatch);
  std::string text;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) text += buf;
  const int st = pclose(p);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  if (st != 0 || text.empty()) {
    const int rc = st == -1 ? -1 : WIFEXITED(st) ? WEXITSTATUS(st) : 128;
    throw std::runtime_error(o.sbatch + " failed (exit status " + std::to_string(rc) + "): " +
                             (text.empty() ? "no output" : text) + " (script kept: " + script_path + ")");
  }
  // --parsable: "jobid[;cluster]"
  return text.substr(0, text.find(';'));
}

}  // namespace softpair::run
