// The report tables against a tiny store built from the fixture episode records in
// tests/data/fixtures/episodes (hand-made records, not model output; values chosen so every
// cell can be checked by hand).
#include "report/paper_tables.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "eval/results_store.h"
#include "report/labels.h"
#include "report/table_format.h"

namespace ifl::report {
namespace {

// A store built from every record of one fixture folder.
class FixtureStoreBase : public ::testing::Test {
 protected:
  void Load(const std::string& folder, int expected_files) {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "ifl_report_test_XXXXXX").string();
    dir_ = mkdtemp(pattern.data());
    auto store = eval::ResultsStore::Open(dir_ / "fixtures.sqlite");
    ASSERT_TRUE(store) << store.error().ToString();
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      auto record = ReadJsonFile(entry.path());
      ASSERT_TRUE(record) << record.error().ToString();
      auto inserted = store->InsertRecord(*record);
      ASSERT_TRUE(inserted) << inserted.error().ToString();
      ASSERT_EQ(*inserted, eval::InsertOutcome::kInserted) << entry.path();
      ++files;
    }
    ASSERT_EQ(files, expected_files);
    auto summaries = store->Summaries();
    ASSERT_TRUE(summaries);
    episodes_ = std::move(*summaries);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path dir_;
  std::vector<eval::EpisodeSummary> episodes_;
};

class FixtureStore : public FixtureStoreBase {
 protected:
  void SetUp() override { Load("tests/data/fixtures/episodes", 8); }
};

// tests/data/fixtures/episodes-noise: instructflow on pyramid and line, seeds 1-2, clean,
// pose sigma 0.01 and 0.02, incorrect and incomplete feedback; proc3s on pyramid seed 1 clean
// and at sigma 0.01; one episode under pose noise and incorrect feedback at once (in neither
// Table 3 nor 4). Successes (seed 1, seed 2):
//   instructflow  clean     pyramid 1 1  line 1 1
//                 σ 0.01    pyramid 1 0  line 1 1
//                 σ 0.02    pyramid 0 0  line 1 0
//                 incorrect pyramid 0 1  line 1 0
//                 incomplete pyramid 1 1 line 0 1
//   proc3s        clean pyramid 1; σ 0.01 pyramid 0
// Failed episodes report 60 s and 3 rounds, successful ones 20 s and 0 rounds.
class NoiseFixtureStore : public FixtureStoreBase {
 protected:
  void SetUp() override { Load("tests/data/fixtures/episodes-noise", 23); }
};

TEST_F(NoiseFixtureStore, Table3IsSuccessPerSigmaWithTheAverageDrop) {
  const PaperTable t3 = Table3PoseNoise(episodes_);
  EXPECT_EQ(ToMarkdown(t3),
            "**Table 3: Success rate (%) under perceptual noise (Gaussian σ on object "
            "positions)**\n\n"
            "| Method | Noise | Pyramid | Line | Avg | Avg. Drop |\n"
            "|---|---|---|---|---|---|\n"
            "| PRoC3S | No noise | 100% (1/1) | – | 100% | – |\n"
            "| PRoC3S | σ = 0.01 | 0% (0/1) | – | 0% | 100.0% |\n"
            "| InstructFlow | No noise | 100% (2/2) | 100% (2/2) | 100% | – |\n"
            "| InstructFlow | σ = 0.01 | 50% (1/2) | 100% (2/2) | 75% | 25.0% |\n"
            "| InstructFlow | σ = 0.02 | 0% (0/2) | 50% (1/2) | 25% | 75.0% |\n");
  EXPECT_EQ(t3.rows[3].condition, "pose=0.01");
  EXPECT_EQ(t3.rows[3].drop.n, 2);
}

TEST_F(NoiseFixtureStore, Table4IsSuccessUnderIncorrectAndIncompleteFeedback) {
  const PaperTable t4 = Table4FeedbackNoise(episodes_);
  EXPECT_EQ(ToMarkdown(t4),
            "**Table 4: Success rate (%) under incorrect and incomplete feedback**\n\n"
            "| Method | Feedback | Pyramid | Line | Avg | Avg. Drop |\n"
            "|---|---|---|---|---|---|\n"
            "| InstructFlow | Ideal feedback | 100% (2/2) | 100% (2/2) | 100% | – |\n"
            "| InstructFlow | Incorrect feedback | 50% (1/2) | 50% (1/2) | 50% | 50.0% |\n"
            "| InstructFlow | Incomplete feedback | 100% (2/2) | 50% (1/2) | 75% | 25.0% |\n");
}

TEST_F(NoiseFixtureStore, CleanTablesIgnoreNoisyEpisodes) {
  EXPECT_EQ(ToMarkdown(Table1Success(episodes_)),
            "**Table 1: Task success rate (%) by task and method**\n\n"
            "| Method | Pyramid | Line | Avg |\n"
            "|---|---|---|---|\n"
            "| PRoC3S | 100% (1/1) | – | 100% |\n"
            "| InstructFlow | 100% (2/2) | 100% (2/2) | 100% |\n");
  const PaperTable t7 = Table7Latency(episodes_);
  EXPECT_EQ(FormatCell(t7, t7.rows[1].cells[0]), "20.00 ± 0.00");  // the 60 s failures are noisy
  const PaperTable t6 = Table6FeedbackRounds(episodes_);
  EXPECT_EQ(FormatCell(t6, t6.rows[1].cells[1]), "0.00 ± 0.00");
}

TEST_F(NoiseFixtureStore, RobustnessCsvAndJsonCarryConditionsAndDrops) {
  auto tables = BuildTables(episodes_, {"3", "4"});
  ASSERT_TRUE(tables);
  const std::string csv = ToCsv(*tables);
  EXPECT_NE(csv.find("\ntable3,instructflow,pyramid,2,1,0.5,,pose=0.01\n"), std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\ntable3,instructflow,drop,2,,0.75,,pose=0.02\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\ntable3,instructflow,avg,4,4,1,,clean\n"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("table3,instructflow,drop,2,,0,,clean"), std::string::npos);
  EXPECT_NE(csv.find("\ntable4,instructflow,line,2,1,0.5,,feedback=incomplete\n"),
            std::string::npos)
      << csv;
  const Json json = ToJson((*tables)[1]);
  EXPECT_EQ(json["condition_header"], "Feedback");
  ASSERT_EQ(json["rows"].size(), 3u);
  EXPECT_EQ(json["rows"][0]["drop"], nullptr);
  EXPECT_EQ(json["rows"][1]["condition"], "feedback=incorrect");
  EXPECT_EQ(json["rows"][1]["condition_label"], "Incorrect feedback");
  EXPECT_DOUBLE_EQ(json["rows"][1]["drop"]["value"].get<double>(), 0.5);
  EXPECT_EQ(json["rows"][1]["drop"]["tasks"], 2);
  EXPECT_EQ(json["rows"][2]["cells"]["pyramid"]["successes"], 2);
  EXPECT_FALSE(ToJson(Table1Success(episodes_)).contains("condition_header"));
}

TEST_F(FixtureStore, Table1MarkdownIsThePaperLayout) {
  const PaperTable t1 = Table1Success(episodes_);
  EXPECT_EQ(ToMarkdown(t1),
            "**Table 1: Task success rate (%) by task and method**\n\n"
            "| Method | Star | Pyramid | Avg |\n"
            "|---|---|---|---|\n"
            "| PRoC3S | 100% (1/1) | 50% (1/2) | 75% |\n"
            "| InstructFlow | 100% (1/1) | 100% (2/2) | 100% |\n");
}

TEST_F(FixtureStore, Table2HoldsInstructFlowAndItsAblations) {
  const PaperTable t2 = Table2Ablations(episodes_);
  ASSERT_EQ(t2.rows.size(), 2u);
  EXPECT_EQ(t2.rows[0].method, "instructflow");
  EXPECT_EQ(t2.rows[1].label, "InstructFlow w/o Planner Agent");
  EXPECT_FALSE(t2.rows[1].cells[0].present);  // no star episode for the ablation
  EXPECT_EQ(FormatCell(t2, t2.rows[1].cells[0]), "–");
  EXPECT_EQ(FormatCell(t2, t2.rows[1].cells[1]), "50% (1/2)");
}

TEST_F(FixtureStore, Table6And7AreMeanPlusMinusPopulationStd) {
  const PaperTable t6 = Table6FeedbackRounds(episodes_);
  ASSERT_EQ(t6.rows.size(), 3u);  // every method, ablations included
  EXPECT_EQ(t6.rows[0].method, "proc3s");
  EXPECT_EQ(FormatCell(t6, t6.rows[0].cells[1]), "3.00 ± 2.00");  // rounds 5, 1
  EXPECT_EQ(FormatCell(t6, t6.rows[1].cells[1]), "2.00 ± 1.00");  // rounds 1, 3
  EXPECT_EQ(FormatCell(t6, t6.rows[0].cells[0]), "0.00 ± 0.00");  // no metrics: 0 rounds

  const PaperTable t7 = Table7Latency(episodes_);
  EXPECT_EQ(FormatCell(t7, t7.rows[0].cells[1]), "100.00 ± 50.00");  // 150 s, 50 s
  EXPECT_EQ(FormatCell(t7, t7.rows[0].cells[0]), "–");  // star/proc3s reports no wall time
  EXPECT_EQ(FormatCell(t7, t7.rows[1].cells[0]), "20.50 ± 0.00");
}

TEST_F(FixtureStore, ModelTimeIsSeparatedFromEverythingElse) {
  auto model = CostTable(episodes_, "model-time");
  auto other = CostTable(episodes_, "other-time");
  ASSERT_TRUE(model && other);
  // pyramid/instructflow: wall 60, 100; model 45, 70; other 15, 30.
  EXPECT_EQ(FormatCell(*model, model->rows[1].cells[1]), "57.50 ± 12.50");
  EXPECT_EQ(FormatCell(*other, other->rows[1].cells[1]), "22.50 ± 7.50");
  auto tokens = CostTable(episodes_, "tokens");
  ASSERT_TRUE(tokens);
  EXPECT_EQ(FormatCell(*tokens, tokens->rows[1].cells[1]), "8200 ± 2300");  // 5900, 10500
  EXPECT_FALSE(CostTable(episodes_, "latency"));
}

TEST_F(FixtureStore, CsvAndJsonCarryTheNumbers) {
  auto tables = BuildTables(episodes_, {"1", "6"});
  ASSERT_TRUE(tables);
  const std::string csv = ToCsv(*tables);
  EXPECT_TRUE(csv.starts_with("table,method,task,n,successes,value,std,condition\n"));
  EXPECT_NE(csv.find("\ntable1,proc3s,pyramid,2,1,0.5,,clean\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\ntable1,proc3s,avg,3,2,0.75,,clean\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\ntable6,proc3s,pyramid,2,,3,2,clean\n"), std::string::npos) << csv;

  const Json json = ToJson((*tables)[0]);
  EXPECT_EQ(json["id"], "table1");
  EXPECT_EQ(json["tasks"], (Json{"star", "pyramid"}));
  const Json& cell = json["rows"][0]["cells"]["pyramid"];
  EXPECT_EQ(cell["n"], 2);
  EXPECT_EQ(cell["successes"], 1);
  EXPECT_DOUBLE_EQ(cell["success_rate"].get<double>(), 0.5);
  auto rendered = ParseJson(RenderTables(*tables, TableFormat::kJson), "render");
  ASSERT_TRUE(rendered);
  EXPECT_EQ(rendered->size(), 2u);
  EXPECT_EQ((*rendered)[1]["rows"][0]["cells"]["pyramid"]["std"], 2.0);
}

TEST_F(FixtureStore, TableSelection) {
  auto paper = BuildTables(episodes_, {"paper"});
  ASSERT_TRUE(paper);
  ASSERT_EQ(paper->size(), 6u);
  EXPECT_EQ((*paper)[2].id, "table3");
  EXPECT_EQ((*paper)[5].id, "table7");
  auto all = BuildTables(episodes_, {"all"});
  ASSERT_TRUE(all);
  EXPECT_EQ(all->size(), 14u);  // the paper's, 5, vlm and the six cost tables
  auto bad = BuildTables(episodes_, {"8"});
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("1, 2, 3, 4, 5, 6, 7, vlm"), std::string::npos);
  // A store without noisy episodes: Tables 3 and 4 say how to fill them.
  EXPECT_TRUE((*paper)[2].rows.empty());
  EXPECT_NE(ToMarkdown((*paper)[2]).find("(no episodes under pose noise (bench --pose-noise"),
            std::string::npos);
}

// tests/data/fixtures/episodes-vision (hand-made records): seeds 1-2 of pyramid and unstack,
// with and without --vision. Successes (seed 1, seed 2):
//   instructflow         pyramid 1 0  unstack 0 0   (and line 1: no vision run there)
//   instructflow~vision  pyramid 1 1  unstack 1 0
//   proc3s               pyramid 0 0
//   proc3s~vision        pyramid 1 0
//   cap                  pyramid 1    (no vision run: not in Table 5)
// Both goal checks (--goal-check both) on instructflow: pyramid seed 1 two executions
// (disagree, agree), seed 2 one (agree); unstack seed 1 one (disagree).
class VisionFixtureStore : public FixtureStoreBase {
 protected:
  void SetUp() override { Load("tests/data/fixtures/episodes-vision", 14); }
};

TEST_F(VisionFixtureStore, Table5ComparesEachMethodWithAndWithoutVision) {
  const PaperTable t = Table5Vision(episodes_);
  EXPECT_EQ(t.tasks, (std::vector<std::string>{"pyramid", "unstack"}));
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[0].method, "proc3s");
  EXPECT_EQ(t.rows[1].label, "PRoC3S (w/ vision)");
  EXPECT_EQ(t.rows[2].method, "instructflow");
  EXPECT_EQ(t.rows[3].method, "instructflow~vision");
  EXPECT_DOUBLE_EQ(t.rows[2].cells[0].value, 0.5);
  EXPECT_DOUBLE_EQ(t.rows[2].cells[1].value, 0.0);
  EXPECT_DOUBLE_EQ(t.rows[3].cells[0].value, 1.0);
  EXPECT_DOUBLE_EQ(t.rows[3].cells[1].value, 0.5);
  EXPECT_DOUBLE_EQ(t.rows[1].cells[0].value, 0.5);
  EXPECT_FALSE(t.rows[0].cells[1].present);  // proc3s never ran unstack
  EXPECT_NE(ToMarkdown(t).find("| InstructFlow (w/ vision) | 100% (2/2) | 50% (1/2) |"),
            std::string::npos)
      << ToMarkdown(t);
  // Table 1 is the comparison without vision.
  for (const TableRow& row : Table1Success(episodes_).rows) {
    EXPECT_FALSE(IsVision(row.method)) << row.method;
  }
  // "paper" adds Table 5 and the agreement table when the store has such episodes.
  auto paper = BuildTables(episodes_, {"paper"});
  ASSERT_TRUE(paper);
  ASSERT_EQ(paper->size(), 8u);
  EXPECT_EQ((*paper)[4].id, "table5");
  EXPECT_EQ((*paper)[7].id, "vlm");
}

TEST_F(VisionFixtureStore, VlmAgreementCountsTheExecutionsBothChecksJudged) {
  const PaperTable t = VlmAgreement(episodes_);
  EXPECT_EQ(t.tasks, (std::vector<std::string>{"pyramid", "unstack"}));
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0].method, "instructflow");
  EXPECT_EQ(t.rows[0].cells[0].n, 3);
  EXPECT_EQ(t.rows[0].cells[0].successes, 2);
  EXPECT_EQ(t.rows[0].cells[1].n, 1);
  EXPECT_EQ(t.rows[0].cells[1].successes, 0);
  EXPECT_NE(ToMarkdown(t).find("67% (2/3)"), std::string::npos) << ToMarkdown(t);
  int positives = 0, negatives = 0;
  for (const auto& e : episodes_) {
    positives += e.vlm_false_positives;
    negatives += e.vlm_false_negatives;
  }
  EXPECT_EQ(positives, 1);  // pyramid seed 1 round 0: the VLM said met, the check did not
  EXPECT_EQ(negatives, 1);  // unstack seed 1
}

TEST(Labels, PaperOrderFirstThenAlphabetical) {
  EXPECT_EQ(OrderTasks({"zeta", "ycb-stacking", "star", "alpha", "pyramid", "star"}),
            (std::vector<std::string>{"star", "pyramid", "ycb-stacking", "alpha", "zeta"}));
  EXPECT_EQ(OrderMethods({"mine", "instructflow", "llm3", "cap", "proc3s"}),
            (std::vector<std::string>{"llm3", "cap", "proc3s", "instructflow", "mine"}));
  EXPECT_EQ(TaskLabel("ycb-packing"), "YCB-Packing");
  EXPECT_EQ(TaskLabel("tower-4"), "Tower-4");
  EXPECT_EQ(MethodLabel("llm3"), "LLM³");
  EXPECT_TRUE(IsAblation("instructflow-no-constraint"));
  EXPECT_FALSE(IsAblation("instructflow"));
  EXPECT_EQ(
      OrderMethods({"instructflow~vision", "proc3s", "instructflow", "proc3s~vision"}),
      (std::vector<std::string>{"proc3s", "proc3s~vision", "instructflow", "instructflow~vision"}));
}

TEST(Tables, EmptyStoreGivesEmptyTables) {
  const PaperTable t = Table1Success({});
  EXPECT_TRUE(t.rows.empty());
  EXPECT_NE(ToMarkdown(t).find("(no episodes)"), std::string::npos);
  EXPECT_EQ(ToCsv({t}), "table,method,task,n,successes,value,std,condition\n");
}

}  // namespace
}  // namespace ifl::report
