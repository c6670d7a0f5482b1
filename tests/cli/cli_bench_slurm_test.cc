// `instructflow bench submit --slurm` and `bench status` against a real Slurm: a private
// single-node cluster (tests/support/slurm_cluster.h: Debian's slurm-wlm and munge, started
// from a generated configuration, stopped by PID). A 2-shard grid with the `command:` fixture
// model (tests/data/fixtures/serve_bench_fixture.py) runs as an array job whose shard 2 first
// meets a model outage: status shows it failed, submitting again reruns only shard 2, and the
// merge job's tables equal those of a local run of the same grid. The API key reaches the jobs
// through the environment and is written nowhere in the run folder. Skipped, with the reason,
// where Slurm or munge is not installed.
#include <fmt/core.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "cli_runner.h"
#include "eval/grid.h"
#include "eval/results_store.h"
#include "slurm_cluster.h"

namespace ifl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using testing_support::RunResult;
using testing_support::SlurmCluster;

fs::path CliBenchSlurmDir() { return testing_support::ScratchDir("cli_bench_slurm"); }
RunResult CliBenchSlurmRunCli(const std::string& args) {
  return testing_support::RunCli(args, CliBenchSlurmDir());
}
fs::path Path(const std::string& name) { return CliBenchSlurmDir() / name; }

const std::string kSecret = "sk-ifl-test-not-a-real-key-5f3a9c";

class CliBenchSlurmTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::remove_all(CliBenchSlurmDir());
    fs::create_directories(CliBenchSlurmDir());
  }
  void TearDown() override { fs::remove_all(CliBenchSlurmDir()); }
};

std::set<eval::EpisodeKey> Done(const fs::path& store) {
  auto opened = eval::ResultsStore::Open(store, /*read_only=*/true);
  EXPECT_TRUE(opened) << opened.error().ToString();
  if (!opened) return {};
  return *opened->DoneKeys();
}

// Waits until the private cluster's queue holds no pending or running job.
bool QueueDrains(double seconds) {
  return SlurmCluster::WaitFor(
      [] { return SlurmCluster::Output("squeue --noheader && echo drained") == "drained\n"; },
      seconds);
}

TEST_F(CliBenchSlurmTest, BadSubmissionsAreOneLineErrorsAndSubmitNothing) {
  const std::string run = Path("run").string();
  const std::string grid = " --tasks line --methods instructflow --seeds 1-2 --llm command:true";
  using testing_support::ExpectOneLineError;
  ExpectOneLineError(CliBenchSlurmRunCli("bench submit --dir " + run + grid), "--slurm");
  ExpectOneLineError(CliBenchSlurmRunCli("bench submit --slurm" + grid), "--dir");
  ExpectOneLineError(
      CliBenchSlurmRunCli("bench submit --slurm --dir " + run + grid + " --store x.sqlite"),
      "--store");
  ExpectOneLineError(
      CliBenchSlurmRunCli("bench submit --slurm --dir " + run + grid + " --shard 1/2"), "--shard");
  ExpectOneLineError(CliBenchSlurmRunCli("bench submit --slurm --shards 3 --dir " + run + grid),
                     "--shards must be between 1 and the grid's 2");
  ExpectOneLineError(CliBenchSlurmRunCli("bench submit --slurm --shards 0 --dir " + run + grid),
                     "--shards");
  ExpectOneLineError(
      CliBenchSlurmRunCli("bench submit --slurm --dir " + run + grid + " --tables 5"), "5");
  ExpectOneLineError(CliBenchSlurmRunCli("bench submit --slurm --dir " + run +
                                         " --tasks line --methods nosuch --llm command:true"),
                     "nosuch");
  ExpectOneLineError(
      CliBenchSlurmRunCli("bench submit --slurm --dir " + run + grid + " --sbatch-arg=--array=1"),
      "--array");
  ExpectOneLineError(
      CliBenchSlurmRunCli("bench submit --slurm --dir " + run + grid + " --sampler annealing"),
      "--sampler: unknown sampler");
  EXPECT_FALSE(fs::exists(run));
  ExpectOneLineError(CliBenchSlurmRunCli("bench status " + run), "submit.json");

  // Without Slurm's commands on PATH: a clear error, and no submit.json claims a submission.
  const char* build = std::getenv("IFL_BUILD_DIR");
  ASSERT_NE(build, nullptr);
  const std::string command = "env PATH=/nonexistent " +
                              (fs::path(build) / "src" / "cli" / "instructflow").string() +
                              " bench submit --slurm --dir " + run + grid + " >" +
                              Path("o.txt").string() + " 2>" + Path("e.txt").string();
  const int status = std::system(command.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_THAT(testing_support::Slurp(Path("e.txt")), HasSubstr("sbatch not found on PATH"));
  EXPECT_FALSE(fs::exists(fs::path(run) / "submit.json"));
}

TEST_F(CliBenchSlurmTest, TwoShardArrayMergesToTheLocalTablesAndResubmitsOnlyTheFailedShard) {
  if (const std::string reason = SlurmCluster::Unavailable(); !reason.empty()) {
    GTEST_SKIP() << reason;
  }
  SlurmCluster cluster;
  ASSERT_EQ(cluster.Start(Path("cluster")), "");
  // Set after the daemons started: the jobs can only get it from the submitting environment.
  ::setenv("OPENAI_API_KEY", kSecret.c_str(), 1);

  // The fixture model, refusing to answer without the key, and failing in array task 2 while
  // the outage file exists.
  const fs::path outage = Path("outage"), model = Path("model.sh");
  std::ofstream(model) << "#!/bin/sh\n"
                       << "[ \"$OPENAI_API_KEY\" = '" << kSecret << "' ] || exit 9\n"
                       << "if [ \"${SLURM_ARRAY_TASK_ID:-}\" = 2 ] && [ -e '" << outage.string()
                       << "' ]; then exit 8; fi\n"
                       << "exec python3 tests/data/fixtures/serve_bench_fixture.py "
                          "tests/data/fixtures/bench_line.fixture.jsonl\n";
  // The fewest seeds that give both shards an episode (the assignment hashes the key).
  int seeds = 2;
  auto split = [](int n) {
    eval::Grid grid{{"line"}, {"instructflow"}, {}};
    for (int s = 1; s <= n; ++s) grid.seeds.push_back(s);
    return !grid.Keys({1, 2}).empty() && !grid.Keys({2, 2}).empty();
  };
  while (!split(seeds)) ++seeds;
  ASSERT_LE(seeds, 4);
  const std::string options = fmt::format(
      "--tasks line --methods instructflow --budget 2 --max-rounds 1 --no-cache --seeds 1-{} "
      "--llm \"command:sh {}\"",
      seeds, model.string());
  const std::string tables = "1,6,model-calls";

  RunResult local = CliBenchSlurmRunCli("bench " + options + " --jobs 2 --no-progress --store " +
                                        Path("local.sqlite").string());
  ASSERT_EQ(local.code, 0) << local.out << local.err;
  RunResult local_tables = CliBenchSlurmRunCli(
      "report tables --store " + Path("local.sqlite").string() + " --tables " + tables);
  ASSERT_EQ(local_tables.code, 0) << local_tables.err;

  const fs::path run = Path("run");
  const std::string submit = "bench submit --slurm --shards 2 --time 5 --tables " + tables +
                             " --dir " + run.string() + " " + options;
  std::ofstream(outage) << "down\n";
  RunResult first = CliBenchSlurmRunCli(submit);
  ASSERT_EQ(first.code, 0) << first.out << first.err;
  EXPECT_THAT(first.out, HasSubstr("submitted shards 1-2 as array job "));
  EXPECT_THAT(first.out, HasSubstr("submitted merge job "));
  ASSERT_TRUE(QueueDrains(90)) << SlurmCluster::Output("squeue");

  RunResult failed = CliBenchSlurmRunCli("bench status " + run.string());
  EXPECT_EQ(failed.code, 1) << failed.out << failed.err;
  EXPECT_THAT(failed.out, HasSubstr("shard 1: done, "));
  EXPECT_THAT(failed.out, HasSubstr("shard 2: failed, 0/"));
  EXPECT_THAT(failed.out, HasSubstr("_2 FAILED)"));
  EXPECT_TRUE(fs::exists(run / "tables.md"));  // the merge ran after the failed shard too

  fs::remove(outage);
  RunResult second = CliBenchSlurmRunCli(submit);
  ASSERT_EQ(second.code, 0) << second.out << second.err;
  EXPECT_THAT(second.out, HasSubstr("shard 1: done, "));
  EXPECT_THAT(second.out, HasSubstr("shard 2: failed, "));
  EXPECT_THAT(second.out, HasSubstr("submitted shard 2 as array job "));
  ASSERT_TRUE(QueueDrains(90)) << SlurmCluster::Output("squeue");

  RunResult done = CliBenchSlurmRunCli("bench status " + run.string());
  EXPECT_EQ(done.code, 0) << done.out << done.err;
  EXPECT_THAT(done.out, HasSubstr("shard 1: done, "));
  EXPECT_THAT(done.out, HasSubstr("shard 2: done, "));
  EXPECT_THAT(done.out, HasSubstr(fmt::format("holds {0}/{0}\n", seeds)));
  EXPECT_EQ(testing_support::Slurp(run / "tables.md"), local_tables.out);
  EXPECT_EQ(Done(run / "results.sqlite"), Done(Path("local.sqlite")));
  // Shard 1 ran once: one array job's log.
  int shard1_logs = 0;
  for (const auto& entry : fs::directory_iterator(run / "logs")) {
    shard1_logs += entry.path().filename().string().starts_with("shard-1-");
  }
  EXPECT_EQ(shard1_logs, 1);

  RunResult again = CliBenchSlurmRunCli(submit);
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_THAT(again.out, HasSubstr("nothing to submit: every shard is done"));
  EXPECT_THAT(again.out, Not(HasSubstr("submitted")));

  // The key reached the jobs (the model refuses without it) and is written nowhere.
  for (const auto& entry : fs::recursive_directory_iterator(run)) {
    if (!entry.is_regular_file()) continue;
    EXPECT_THAT(testing_support::Slurp(entry.path()), Not(HasSubstr(kSecret))) << entry.path();
  }
  ::unsetenv("OPENAI_API_KEY");
  cluster.Stop();
}

// A result-changing option reaches the shards: with --sampler guided the merged store holds the
// guided method's key ("instructflow~sampler=guided"), as a local bench with it would.
TEST_F(CliBenchSlurmTest, TheSamplerReachesTheShardsAndTheirStoreKeys) {
  if (const std::string reason = SlurmCluster::Unavailable(); !reason.empty()) {
    GTEST_SKIP() << reason;
  }
  SlurmCluster cluster;
  ASSERT_EQ(cluster.Start(Path("cluster")), "");
  const fs::path run = Path("run");
  RunResult submit = CliBenchSlurmRunCli(
      "bench submit --slurm --shards 1 --time 5 --dir " + run.string() +
      " --tasks line --methods instructflow --sampler guided --budget 2 --max-rounds 0 "
      "--no-cache --seeds 1 --llm \"command:python3 tests/data/fixtures/serve_bench_fixture.py "
      "tests/data/fixtures/bench_line.fixture.jsonl\"");
  ASSERT_EQ(submit.code, 0) << submit.out << submit.err;
  EXPECT_THAT(testing_support::Slurp(run / "shards.sbatch"), HasSubstr("'--sampler=guided'"));
  ASSERT_TRUE(QueueDrains(90)) << SlurmCluster::Output("squeue");
  RunResult done = CliBenchSlurmRunCli("bench status " + run.string());
  std::string logs;
  for (const auto& entry : fs::directory_iterator(run / "logs")) {
    logs += testing_support::Slurp(entry.path());
  }
  EXPECT_EQ(done.code, 0) << done.out << done.err << logs;
  const std::set<eval::EpisodeKey> keys = Done(run / "results.sqlite");
  ASSERT_EQ(keys.size(), 1u);
  EXPECT_EQ(keys.begin()->method, "instructflow~sampler=guided");
  cluster.Stop();
}

}  // namespace
}  // namespace ifl
