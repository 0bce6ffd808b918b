// The Slurm job array of a sweep (lib/run/slurm.hpp): time limits in every
// sbatch format, the option checks, and what the batch script must carry for
// a task to checkpoint at its time limit and requeue. The cluster itself is
// exercised by tests/run/slurm.sh.
#include "run/slurm.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace softpair::run;

TEST(SlurmTime, EverySbatchFormat) {
  EXPECT_EQ(slurmSeconds("90"), 90 * 60);               // minutes
  EXPECT_EQ(slurmSeconds("5:30"), 5 * 60 + 30);         // minutes:seconds
  EXPECT_EQ(slurmSeconds("24:00:00"), 24 * 3600);       // hours:minutes:seconds
  EXPECT_EQ(slurmSeconds("2-12"), 2 * 86400 + 12 * 3600);
  EXPECT_EQ(slurmSeconds("1-00:30"), 86400 + 30 * 60);
  EXPECT_EQ(slurmSeconds("1-02:03:04"), 86400 + 2 * 3600 + 3 * 60 + 4);
}

TEST(SlurmTime, MalformedLimitsAreRefusedByName) {
  for (const char* bad : {"", "abc", "1:2:3:4", "1-", "-5", "1h", "10:", "1-2-3", "1:-2"}) {
    try {
      slurmSeconds(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("sbatch --time"), std::string::npos) << e.what();
    }
  }
}

TEST(SlurmOptions, WarningMustFitInsideTheLimit) {
  SlurmOptions o;
  o.time = "10";  // 600 s
  o.signal_seconds = 300;
  EXPECT_NO_THROW(checkSlurmOptions(o));
  o.signal_seconds = 600;
  EXPECT_THROW(checkSlurmOptions(o), std::invalid_argument);
  o.signal_seconds = 0;
  EXPECT_THROW(checkSlurmOptions(o), std::invalid_argument);
  o.signal_seconds = 60;
  o.threads = 0;
  EXPECT_THROW(checkSlurmOptions(o), std::invalid_argument);
  o.threads = 4;
  o.extra = {"account=x"};  // not an option
  EXPECT_THROW(checkSlurmOptions(o), std::invalid_argument);
  o.extra = {"--account=x"};
  EXPECT_NO_THROW(checkSlurmOptions(o));
  o.partition = "two words";
  EXPECT_THROW(checkSlurmOptions(o), std::invalid_argument);
}

TEST(SlurmScript, OneTaskPerRunWithWarningAndRequeue) {
  SlurmArray job;
  job.job_name = "softpair-fig07-paper";
  job.executable = "/opt/soft pair/softpair";  // a space: quoted
  job.sweep_path = "/r/reproductions/fig07/sweep.toml";
  job.tier = "paper";
  job.out = "/r/data/results/fig07/paper";
  job.names = {"la1_a", "la10_b", "la100_c"};
  SlurmOptions o;
  o.time = "1-00:00:00";
  o.partition = "long";
  o.threads = 8;
  o.signal_seconds = 600;
  o.max_parallel = 50;
  o.extra = {"--account=lbm"};
  const std::string s = slurmArrayScript(job, o);
  for (const char* line : {"#SBATCH --array=0-2%50\n", "#SBATCH --cpus-per-task=8\n", "#SBATCH --time=1-00:00:00\n",
                           "#SBATCH --partition=long\n", "#SBATCH --signal=B:USR1@600\n", "#SBATCH --requeue\n",
                           "#SBATCH --open-mode=append\n", "#SBATCH --account=lbm\n",
                           "#SBATCH --output=/r/data/results/fig07/paper/slurm/%A_%a.log\n"})
    EXPECT_NE(s.find(line), std::string::npos) << line;
  EXPECT_NE(s.find("'la1_a' 'la10_b' 'la100_c'"), std::string::npos);
  EXPECT_NE(s.find("'/opt/soft pair/softpair' sweep '/r/reproductions/fig07/sweep.toml' --tier 'paper'"), std::string::npos);
  EXPECT_NE(s.find("--task \"$name\""), std::string::npos);
  // The warning makes softpair checkpoint (SIGTERM); the task requeues unless the run ended (0), was refused (2) or failed (3).
  EXPECT_NE(s.find("trap 'warned=1; kill -TERM $pid' USR1"), std::string::npos);
  EXPECT_NE(s.find("if [ $warned = 1 ] && [ $rc != 0 ] && [ $rc != 2 ] && [ $rc != 3 ]"), std::string::npos);
  EXPECT_NE(s.find("scontrol requeue \"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\""), std::string::npos);
  o.max_parallel = 0;
  EXPECT_NE(slurmArrayScript(job, o).find("#SBATCH --array=0-2\n"), std::string::npos);
  job.names.clear();
  EXPECT_THROW(slurmArrayScript(job, o), std::invalid_argument);
}
