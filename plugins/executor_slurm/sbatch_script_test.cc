#include "plugins/executor_slurm/sbatch_script.h"

#include <climits>
#include <sstream>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/registry.h"

namespace optionher {
namespace {

SweepPlan TwoCells() {
  SweepPlan plan{"tiny", "/s", {}};
  for (const auto& [id, seed] : std::vector<std::pair<std::string, long long>>{{"horizon=64", 1}, {"horizon=128", 0}}) {
    CellJob job;
    job.cell_id = id;
    job.seed = seed;
    job.run_dir = "/s/" + id + "/seed_" + std::to_string(seed);
    job.stdout_path = "/s/" + id + "/logs/seed_" + std::to_string(seed) + ".out";
    job.stderr_path = "/s/" + id + "/logs/seed_" + std::to_string(seed) + ".err";
    job.command = {"/bin/optionher", "run", "/s/" + id + "/cell.json", "--out", "/s/" + id, "--seed",
                   std::to_string(seed), "--resume", "--no-progress"};
    plan.jobs.push_back(job);
  }
  return plan;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::unique_ptr<Executor> Slurm(const Json& given) {
  const auto& entry = Registry<Executor>::Get().Find("slurm");
  return entry.factory(Params(ResolveParams(entry.info.schema, given, "executor")));
}

TEST(SbatchScript, GoldenWithEveryOption) {
  SbatchSettings s;
  s.job_name = "optionher-tiny";
  s.throttle = 2;
  s.time = "4:00:00";
  s.partition = "cpu";
  s.account = "rl-lab";
  s.qos = "long";
  s.mem = "4G";
  s.cpus_per_task = 1;
  s.signal_seconds = 120;
  s.extra = {"--constraint=avx2", "--exclude=node7"};
  s.log_dir = "/s/_slurm/logs";
  const std::vector<std::string> expected = {
      "#!/bin/bash",
      "# Slurm job array of the OptionHER sweep 'tiny' in /s: one task per cell to run.",
      "# Written by `optionher sweep --executor slurm`. Submitting it again is safe: each task resumes",
      "# its run from the last checkpoint, and a run that is already done returns at once.",
      "#SBATCH --job-name=optionher-tiny",
      "#SBATCH --array=0-1%2",
      "#SBATCH --ntasks=1",
      "#SBATCH --cpus-per-task=1",
      "#SBATCH --time=4:00:00",
      "#SBATCH --partition=cpu",
      "#SBATCH --account=rl-lab",
      "#SBATCH --qos=long",
      "#SBATCH --mem=4G",
      "#SBATCH --requeue",
      "#SBATCH --signal=B:TERM@120",
      "#SBATCH --open-mode=append",
      "#SBATCH --output=\"/s/_slurm/logs/%A_%a.out\"",
      "#SBATCH --constraint=avx2",
      "#SBATCH --exclude=node7",
      "set -eu",
      "# One thread per run: the array is the parallelism.",
      "export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 OPTIONHER_SWEEP_CELL=1",
      "case \"${SLURM_ARRAY_TASK_ID}\" in",
      "  0) exec /bin/optionher run /s/horizon=64/cell.json --out /s/horizon=64 --seed 1 --resume --no-progress "
      ">>/s/horizon=64/logs/seed_1.out 2>>/s/horizon=64/logs/seed_1.err ;;",
      "  1) exec /bin/optionher run /s/horizon=128/cell.json --out /s/horizon=128 --seed 0 --resume --no-progress "
      ">>/s/horizon=128/logs/seed_0.out 2>>/s/horizon=128/logs/seed_0.err ;;",
      "  *) echo \"no cell for array task ${SLURM_ARRAY_TASK_ID}\" >&2; exit 2 ;;",
      "esac",
  };
  EXPECT_EQ(Lines(RenderSbatchScript(TwoCells(), s)), expected);
}

TEST(SbatchScript, DefaultsLeaveOutUnsetOptions) {
  std::ostringstream out;
  Slurm(Json::object())->Describe(TwoCells(), out);
  const std::string script = out.str();
  const auto lines = Lines(script);
  const auto has = [&lines](const std::string& l) { return std::find(lines.begin(), lines.end(), l) != lines.end(); };
  EXPECT_TRUE(has("#SBATCH --array=0-1")) << script;  // no throttle
  EXPECT_TRUE(has("#SBATCH --time=1:00:00"));
  EXPECT_TRUE(has("#SBATCH --signal=B:TERM@120"));
  EXPECT_TRUE(has("#SBATCH --requeue"));
  EXPECT_TRUE(has("#SBATCH --output=\"/s/_slurm/logs/%A_%a.out\""));
  for (const char* absent : {"--partition", "--account", "--qos", "--mem"}) {
    EXPECT_EQ(script.find(absent), std::string::npos) << absent;
  }
  // Every #SBATCH line comes before the first command, or sbatch ignores it.
  bool command_seen = false;
  for (const auto& l : lines) {
    if (l.rfind("#SBATCH", 0) == 0) {
      EXPECT_FALSE(command_seen) << l;
    }
    if (!l.empty() && l[0] != '#') command_seen = true;
  }
}

TEST(SbatchScript, ExecutorParametersReachTheScript) {
  std::ostringstream out;
  Slurm({{"jobs", 5}, {"time", "30"}, {"signal_seconds", 0}, {"partition", "gpu"}, {"extra", " --gres=gpu:1  "}})
      ->Describe(TwoCells(), out);
  const std::string script = out.str();
  for (const char* line : {"#SBATCH --array=0-1%5\n", "#SBATCH --time=30\n", "#SBATCH --partition=gpu\n",
                           "#SBATCH --gres=gpu:1\n"}) {
    EXPECT_NE(script.find(line), std::string::npos) << line << script;
  }
  EXPECT_EQ(script.find("--signal"), std::string::npos) << "signal_seconds=0 sends no early signal";
}

TEST(SbatchScript, BadParametersAreRefusedWhenTheExecutorIsMade) {
  const auto refused = [](const Json& given, const std::string& text) {
    try {
      Slurm(given);
      ADD_FAILURE() << given.dump() << " was accepted";
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  refused({{"time", "an hour"}}, "executor.time: 'an hour' is not a Slurm time limit");
  refused({{"time", "1"}, {"signal_seconds", 60}}, "executor.signal_seconds: 60 s is not shorter than the time limit");
  refused({{"extra", "--constraint=avx2 node7"}}, "executor.extra: 'node7' is not an sbatch option");
  refused({{"jobs", -1}}, "executor.jobs");
  // Nothing that could add a line, a second option or a shell command to the script gets through.
  refused({{"partition", "cpu\n#SBATCH --uid=0"}}, "executor.partition: 'cpu\n#SBATCH --uid=0' is not a Slurm name");
  refused({{"partition", "cpu,"}}, "executor.partition");
  refused({{"account", "a b"}}, "executor.account: 'a b' is not a Slurm name");
  refused({{"account", "a,b"}}, "executor.account");
  refused({{"qos", "long;rm"}}, "executor.qos");
  refused({{"mem", "4G; rm -rf /"}}, "executor.mem: '4G; rm -rf /' is not a Slurm memory size");
  refused({{"mem", "4GB"}}, "executor.mem");
  refused({{"mem", "-4G"}}, "executor.mem");
  refused({{"time", "99:99:99"}}, "executor.time: '99:99:99' is not a Slurm time limit");
  refused({{"time", "1-24"}}, "executor.time");
  refused({{"time", "5:60"}}, "executor.time");
  refused({{"extra", "--output=/tmp/x"}}, "executor.extra: '--output' is set by the sweep's job script itself");
  refused({{"extra", "--array=0-9"}}, "is set by the sweep's job script itself");
  refused({{"extra", "--comment=$(id)"}}, "executor.extra: '--comment=$(id)' is not an sbatch option this sweep");
  refused({{"extra", "--comment=\"x\""}}, "executor.extra");
}

TEST(SbatchScript, FieldsInSlurmSyntaxAreAccepted) {
  EXPECT_NO_THROW(Slurm({{"partition", "cpu,gpu-a100"}, {"account", "rl_lab.2"}, {"qos", "long"}, {"mem", "500M"}}));
  EXPECT_NO_THROW(Slurm({{"mem", "4096"}}));
  EXPECT_NO_THROW(Slurm({{"extra", "--constraint=avx2&ib --exclude=node[1-3] --gres=gpu:1"}}));
}

TEST(SbatchScript, EveryPathIsQuoted) {
  SweepPlan plan = TwoCells();
  plan.sweep_dir = "/scratch/my sweep 100%";
  for (CellJob& job : plan.jobs) {
    job.stdout_path = plan.sweep_dir + "/x/logs/seed_0.out";
    job.stderr_path = plan.sweep_dir + "/x/logs/seed_0.err";
    job.command = {"/opt/option her/optionher", "run", plan.sweep_dir + "/x/cell.json"};
  }
  SbatchSettings s;
  s.job_name = "optionher-tiny";
  s.time = "1:00:00";
  s.log_dir = plan.sweep_dir + "/_slurm/logs";
  const std::string script = RenderSbatchScript(plan, s);
  EXPECT_NE(script.find("in '/scratch/my sweep 100%': one task"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --output=\"/scratch/my sweep 100%%/_slurm/logs/%A_%a.out\"\n"), std::string::npos)
      << script;
  EXPECT_NE(script.find("exec '/opt/option her/optionher' run '/scratch/my sweep 100%/x/cell.json' "
                        ">>'/scratch/my sweep 100%/x/logs/seed_0.out' 2>>'/scratch/my sweep 100%/x/logs/seed_0.err'"),
            std::string::npos)
      << script;
  EXPECT_EQ(SbatchQuote("a\"b\\c"), "\"a\\\"b\\\\c\"");
  std::ostringstream out;
  plan.sweep_dir = "/scratch/a\nb";
  EXPECT_THROW(Slurm(Json::object())->Describe(plan, out), UserError) << "a newline cannot be in a script line";
}

TEST(SbatchScript, SlurmTimeFormats) {
  EXPECT_EQ(SlurmTimeSeconds("90"), 90 * 60);
  EXPECT_EQ(SlurmTimeSeconds("5:30"), 5 * 60 + 30);
  EXPECT_EQ(SlurmTimeSeconds("4:00:00"), 4 * 3600);
  EXPECT_EQ(SlurmTimeSeconds("2-12"), (2 * 24 + 12) * 3600);
  EXPECT_EQ(SlurmTimeSeconds("2-12:30"), (2 * 24 + 12) * 3600 + 30 * 60);
  EXPECT_EQ(SlurmTimeSeconds("1-00:00:05"), 24 * 3600 + 5);
  EXPECT_EQ(SlurmTimeSeconds("UNLIMITED"), LLONG_MAX);
  EXPECT_EQ(SlurmTimeSeconds("90:59"), 90 * 60 + 59) << "the leading field is unbounded";
  EXPECT_EQ(SlurmTimeSeconds("100:00:00"), 100 * 3600);
  EXPECT_EQ(SlurmTimeSeconds("3-23:59:59"), 3 * 86400 + 23 * 3600 + 59 * 60 + 59);
  for (const char* bad : {"", "1h", "1:2:3:4", "-5", "1-", "99999999999999999999999", "99:99:99", "1:60:00",
                          "1:00:60", "5:60", "1-24", "1-00:60", "1-00:00:60", "1-2:3:4:5", " 1:00", "1:00\n"}) {
    EXPECT_FALSE(SlurmTimeSeconds(bad).has_value()) << bad;
  }
}

}  // namespace
}  // namespace optionher
