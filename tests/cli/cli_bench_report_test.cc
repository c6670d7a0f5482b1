// End-to-end tests of `instructflow bench import|merge` and `instructflow report tables`: the
// built binary stores the fixture episode records (tests/data/fixtures/episodes), merges two
// stores and prints the tables; exit codes, stdout and stderr are checked.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_runner.h"
#include "core/json.h"
#include "eval/results_store.h"

namespace ifl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

using testing_support::RunResult;

fs::path Dir() { return testing_support::ScratchDir("cli_bench"); }

RunResult CliBenchReportRunCli(const std::string& args) {
  return testing_support::RunCli(args, Dir());
}

const std::string kFixtures = "tests/data/fixtures/episodes/";

class CliBenchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::remove_all(Dir());
    fs::create_directories(Dir());
  }
  void TearDown() override { fs::remove_all(Dir()); }
  std::string Store(const std::string& name) { return (Dir() / name).string(); }
};

TEST_F(CliBenchTest, ImportMergeAndPrintTables) {
  RunResult a = CliBenchReportRunCli("bench import " + Store("a.sqlite") + " " + kFixtures +
                                     "pyramid-*.json");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out,
            "imported 6 records into " + Store("a.sqlite") + ": 6 new, 0 identical, 0 conflicts\n");
  RunResult b = CliBenchReportRunCli("bench import " + Store("b.sqlite") + " " + kFixtures +
                                     "star-*.json " + kFixtures + "pyramid-proc3s-1.json");
  ASSERT_EQ(b.code, 0) << b.err;
  RunResult m = CliBenchReportRunCli("bench merge " + Store("all.sqlite") + " " +
                                     Store("a.sqlite") + " " + Store("b.sqlite"));
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_EQ(m.out,
            "merged 2 stores into " + Store("all.sqlite") + ": 8 new, 1 identical, 0 conflicts\n");
  EXPECT_EQ(m.err, "");

  RunResult md =
      CliBenchReportRunCli("report tables --store " + Store("all.sqlite") + " --tables 1");
  ASSERT_EQ(md.code, 0) << md.err;
  EXPECT_EQ(md.out,
            "**Table 1: Task success rate (%) by task and method**\n\n"
            "| Method | Star | Pyramid | Avg |\n"
            "|---|---|---|---|\n"
            "| PRoC3S | 100% (1/1) | 50% (1/2) | 75% |\n"
            "| InstructFlow | 100% (1/1) | 100% (2/2) | 100% |\n");
  RunResult csv =
      CliBenchReportRunCli("report tables --store " + Store("all.sqlite") + " --format csv");
  ASSERT_EQ(csv.code, 0) << csv.err;
  EXPECT_THAT(csv.out, HasSubstr("\ntable7,proc3s,pyramid,2,,100,50,clean\n"));
  RunResult json =
      CliBenchReportRunCli("report tables --store " + Store("all.sqlite") + " --format json");
  ASSERT_EQ(json.code, 0) << json.err;
  auto parsed = ParseJson(json.out, "stdout");
  ASSERT_TRUE(parsed) << parsed.error().ToString();
  ASSERT_EQ(parsed->size(), 6u);
  EXPECT_EQ((*parsed)[4]["id"], "table6");
}

TEST_F(CliBenchTest, RobustnessTablesFromOneStore) {
  // Clean and noisy runs of the same episodes share one store (the noise is in the key).
  const std::string noise = "tests/data/fixtures/episodes-noise/";
  RunResult a = CliBenchReportRunCli("bench import " + Store("n.sqlite") + " " + noise + "*.json");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_THAT(a.out, HasSubstr("imported 23 records"));
  EXPECT_THAT(a.out, HasSubstr("23 new, 0 identical, 0 conflicts"));
  RunResult t = CliBenchReportRunCli("report tables --store " + Store("n.sqlite") + " --tables 4");
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_THAT(t.out, HasSubstr("| InstructFlow | Incorrect feedback | 50% (1/2) | 50% (1/2) | "
                               "50% | 50.0% |\n"));
  RunResult csv = CliBenchReportRunCli("report tables --store " + Store("n.sqlite") +
                                       " --tables 1,3 --format csv");
  ASSERT_EQ(csv.code, 0) << csv.err;
  EXPECT_THAT(csv.out, HasSubstr("\ntable1,instructflow,pyramid,2,2,1,,clean\n"));
  EXPECT_THAT(csv.out, HasSubstr("\ntable3,instructflow,pyramid,2,0,0,,pose=0.02\n"));
}

TEST_F(CliBenchTest, MergeReportsConflicts) {
  // The same episode with two different records in two stores.
  const std::string other = (Dir() / "other.json").string();
  auto record = ReadJsonFile(kFixtures + "pyramid-proc3s-2.json");
  ASSERT_TRUE(record);
  (*record)["metrics"]["wall_seconds"] = 51.0;
  std::ofstream(other) << record->dump();
  ASSERT_EQ(CliBenchReportRunCli("bench import " + Store("a.sqlite") + " " + kFixtures +
                                 "pyramid-proc3s-2.json")
                .code,
            0);
  ASSERT_EQ(CliBenchReportRunCli("bench import " + Store("b.sqlite") + " " + other).code, 0);
  RunResult m = CliBenchReportRunCli("bench merge " + Store("m.sqlite") + " " + Store("a.sqlite") +
                                     " " + Store("b.sqlite"));
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_THAT(m.err, StartsWith("conflict: pyramid/proc3s/2: "));
  EXPECT_THAT(m.out, HasSubstr("1 new, 0 identical, 1 conflict\n"));
}

// A conflicting record is resolved as `merge` resolves it (the smaller JSON text is kept), so
// importing A then B keeps the same record as B then A, in two runs or in one.
TEST_F(CliBenchTest, ImportKeepsTheSameRecordWhateverTheOrder) {
  const std::string a = kFixtures + "pyramid-proc3s-2.json";
  const std::string b = (Dir() / "other.json").string();
  auto record = ReadJsonFile(a);
  ASSERT_TRUE(record);
  (*record)["metrics"]["wall_seconds"] = 51.0;
  std::ofstream(b) << record->dump();
  auto kept = [&](const std::string& store) {
    auto s = eval::ResultsStore::Open(store, /*read_only=*/true);
    EXPECT_TRUE(s) << s.error().ToString();
    auto all = s->All();
    EXPECT_TRUE(all && all->size() == 1u);
    return all && all->size() == 1u ? (*all)[0].record : std::string();
  };
  ASSERT_EQ(CliBenchReportRunCli("bench import " + Store("ab.sqlite") + " " + a).code, 0);
  const RunResult ab = CliBenchReportRunCli("bench import " + Store("ab.sqlite") + " " + b);
  ASSERT_EQ(ab.code, 0) << ab.err;
  EXPECT_THAT(ab.err, StartsWith("conflict: pyramid/proc3s/2 is stored with another record; "));
  EXPECT_THAT(ab.out, HasSubstr("0 new, 0 identical, 1 conflict\n"));
  ASSERT_EQ(CliBenchReportRunCli("bench import " + Store("ba.sqlite") + " " + b).code, 0);
  const RunResult ba = CliBenchReportRunCli("bench import " + Store("ba.sqlite") + " " + a);
  ASSERT_EQ(ba.code, 0) << ba.err;
  EXPECT_THAT(ba.err, StartsWith("conflict: pyramid/proc3s/2 is stored with another record; "));
  ASSERT_EQ(CliBenchReportRunCli("bench import " + Store("one_ab.sqlite") + " " + a + " " + b).code,
            0);
  ASSERT_EQ(CliBenchReportRunCli("bench import " + Store("one_ba.sqlite") + " " + b + " " + a).code,
            0);

  // The two records differ, and the kept one is the smaller text in every order.
  auto text_a = ReadJsonFile(a);
  auto text_b = ReadJsonFile(b);
  ASSERT_TRUE(text_a && text_b);
  ASSERT_NE(text_a->dump(), text_b->dump());
  const std::string smaller = std::min(text_a->dump(), text_b->dump());
  EXPECT_EQ(kept(Store("ab.sqlite")), smaller);
  EXPECT_EQ(kept(Store("ba.sqlite")), smaller);
  EXPECT_EQ(kept(Store("one_ab.sqlite")), smaller);
  EXPECT_EQ(kept(Store("one_ba.sqlite")), smaller);
  // Exactly one of the two second imports replaced the stored record, and says so.
  EXPECT_NE(ab.err.find("kept the stored one") == std::string::npos,
            ba.err.find("kept the stored one") == std::string::npos);
  // And merge agrees with import.
  ASSERT_EQ(CliBenchReportRunCli("bench merge " + Store("m.sqlite") + " " + Store("ba.sqlite") +
                                 " " + Store("ab.sqlite"))
                .code,
            0);
  EXPECT_EQ(kept(Store("m.sqlite")), smaller);
}

// A record states its configuration (the "run" object `run` writes, the "bench" one of a grid
// run): `bench import` refuses records of another configuration than the store's, and records
// of different configurations in one import, with one line and exit 2, writing nothing.
TEST_F(CliBenchTest, ImportRefusesRecordsOfAnotherConfiguration) {
  auto with_model = [&](const std::string& fixture, const std::string& model) {
    Json record = *ReadJsonFile(kFixtures + fixture);
    record["run"] = {
        {"llm", model},     {"max_rounds", 5}, {"budget", 0},       {"reasoning", "computed"},
        {"embodied", true}, {"ycb_dir", ""},   {"version", "0.1.0"}};
    const std::string path = (Dir() / (model.substr(7) + "-" + fixture)).string();
    std::ofstream(path) << record.dump();
    return path;
  };
  const std::string a1 = with_model("pyramid-proc3s-1.json", "openai:model-a");
  const std::string a2 = with_model("pyramid-instructflow-1.json", "openai:model-a");
  const std::string b = with_model("pyramid-proc3s-2.json", "openai:model-b");
  ASSERT_EQ(CliBenchReportRunCli("bench import " + Store("s.sqlite") + " " + a1).code, 0);
  testing_support::ExpectOneLineError(
      CliBenchReportRunCli("bench import " + Store("s.sqlite") + " " + b),
      b + " is an episode of another configuration than the store holds (llm: the store has "
          "\"openai:model-a\", the record \"openai:model-b\")");
  {
    auto store = eval::ResultsStore::Open(Store("s.sqlite"));
    ASSERT_TRUE(store.has_value());
    EXPECT_EQ(*store->Count(), 1);  // nothing of the refused import was stored
    auto configuration = store->Configuration();
    ASSERT_TRUE(configuration.has_value() && configuration->has_value());
    EXPECT_EQ((**configuration)["llm"], "openai:model-a");  // the first import's
  }
  RunResult same = CliBenchReportRunCli("bench import " + Store("s.sqlite") + " " + a2);
  EXPECT_EQ(same.code, 0) << same.err;
  EXPECT_THAT(same.out, HasSubstr("1 new"));
  // Two configurations in one import: refused before the store is created.
  testing_support::ExpectOneLineError(
      CliBenchReportRunCli("bench import " + Store("t.sqlite") + " " + a1 + " " + b),
      a1 + " and " + b +
          " are episodes of different configurations (llm: the first has "
          "\"openai:model-a\", the second \"openai:model-b\")");
  EXPECT_FALSE(fs::exists(Store("t.sqlite")));
}

TEST_F(CliBenchTest, BadInputIsAOneLineErrorAndStoresNothing) {
  const std::string bad = (Dir() / "bad.json").string();
  std::ofstream(bad) << R"({"task": "star", "method": "cap", "seed": 1})";
  RunResult r = CliBenchReportRunCli("bench import " + Store("s.sqlite") + " " + kFixtures +
                                     "star-proc3s-1.json " + bad);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, StartsWith("instructflow: error: "));
  EXPECT_THAT(r.err, HasSubstr("bad.json: /success"));
  EXPECT_FALSE(fs::exists(Store("s.sqlite")));  // checked before anything is written

  ASSERT_EQ(CliBenchReportRunCli("bench import " + Store("s.sqlite") + " " + kFixtures +
                                 "star-proc3s-1.json")
                .code,
            0);
  RunResult t = CliBenchReportRunCli("report tables --store " + Store("s.sqlite") + " --tables 8");
  EXPECT_EQ(t.code, 2);
  EXPECT_THAT(t.err, HasSubstr("unknown table '8'"));
  RunResult f =
      CliBenchReportRunCli("report tables --store " + Store("s.sqlite") + " --format xml");
  EXPECT_EQ(f.code, 2);
  EXPECT_THAT(f.err, HasSubstr("unknown format 'xml'"));
  std::ofstream(Dir() / "junk.sqlite") << "not a database";
  RunResult j = CliBenchReportRunCli("report tables --store " + Store("junk.sqlite"));
  EXPECT_EQ(j.code, 2);
  EXPECT_THAT(j.err, StartsWith("instructflow: error: "));
}

}  // namespace
}  // namespace ifl
