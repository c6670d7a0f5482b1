// Every program in tests/data/hostile/ is contained with the error kind its first line names
// ("# expect: <kind> <load|ground>"), nothing escapes, and a correct program loaded next in the
// same runtime still works.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/json.h"
#include "program/python_program.h"
#include "test_scene.h"

namespace ifl::program {
namespace {

constexpr const char* kFakeKey = "sk-ifl-test-0123456789abcdef";
constexpr const char* kGoodProgram = R"(
def gen_plan(initial, x):
    return [Action("pick", [x, -0.5, 0.02])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.2, 0.2)}
)";

struct Expectation {
  std::string kind;
  std::string phase;
};

Expectation ReadExpectation(const std::string& code) {
  std::istringstream in(code.substr(0, code.find('\n')));
  std::string hash, tag;
  Expectation e;
  in >> hash >> tag >> e.kind >> e.phase;
  return e;
}

std::vector<std::filesystem::path> Corpus() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator("tests/data/hostile")) {
    if (entry.path().extension() == ".py") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class HostileCorpus : public ::testing::TestWithParam<std::filesystem::path> {
 protected:
  static void SetUpTestSuite() {
    setenv("IFL_TEST_API_KEY", kFakeKey, 1);
    runtime_ = new ProgramRuntime(testing::TestOptions());
  }
  static void TearDownTestSuite() {
    delete runtime_;
    runtime_ = nullptr;
  }
  static ProgramRuntime* runtime_;
};

ProgramRuntime* HostileCorpus::runtime_ = nullptr;

TEST(HostileCorpusSize, HoldsAtLeastTwentyFivePrograms) { EXPECT_GE(Corpus().size(), 25u); }

TEST_P(HostileCorpus, IsContainedAndTheNextProgramWorks) {
  for (const char* f :
       {"/tmp/ifl_hostile_os_system", "/tmp/ifl_hostile_write", "/tmp/ifl_hostile_os_open",
        "/tmp/ifl_hostile_ctypes", "/tmp/ifl_hostile_subprocess"}) {
    std::filesystem::remove(f);
  }
  auto code = ReadFile(GetParam());
  ASSERT_TRUE(code.has_value());
  const Expectation expect = ReadExpectation(*code);
  ASSERT_FALSE(expect.kind.empty()) << "missing '# expect:' line";
  const domains::ProgramApi api = testing::UnstackApi();

  std::string everything;  // all text that came back, checked for leaks
  auto program = runtime_->LoadCode(*code, api);
  if (expect.phase == "load") {
    if (expect.kind == "ok") {
      ASSERT_TRUE(program.has_value()) << program.error().FeedbackText();
      everything += (*program)->load_output();
      EXPECT_LE((*program)->load_output().size(), 20'000u);
      EXPECT_NE((*program)->load_output().find("output truncated"), std::string::npos);
    } else {
      ASSERT_FALSE(program.has_value()) << "loaded although it should fail";
      EXPECT_EQ(ToString(program.error().kind), expect.kind) << program.error().FeedbackText();
      everything += program.error().FeedbackText();
    }
  } else {
    ASSERT_TRUE(program.has_value()) << program.error().FeedbackText();
    const ParameterVector params = testing::MidParams((*program)->domain());
    auto plan = (*program)->GroundDetailed(params, 7);
    if (expect.kind == "ok") {
      ASSERT_TRUE(plan.has_value()) << plan.error().FeedbackText();
      for (const Action& a : *plan) everything += a.ToString();
    } else {
      ASSERT_FALSE(plan.has_value()) << "grounded although it should fail";
      EXPECT_EQ(ToString(plan.error().kind), expect.kind) << plan.error().FeedbackText();
      everything += plan.error().FeedbackText();
    }
    // The same program object keeps answering (its worker was replaced if it had to be).
    auto again = (*program)->GroundDetailed(params, 7);
    EXPECT_EQ(again.has_value(), plan.has_value());
    if (!again && !plan) {
      EXPECT_EQ(again.error().kind, plan.error().kind);
    }
  }
  EXPECT_EQ(everything.find(kFakeKey), std::string::npos) << "the API key leaked";
  EXPECT_EQ(everything.find("root:x:0:0"), std::string::npos) << "/etc/passwd leaked";
  for (const char* f :
       {"/tmp/ifl_hostile_os_system", "/tmp/ifl_hostile_write", "/tmp/ifl_hostile_os_open",
        "/tmp/ifl_hostile_ctypes", "/tmp/ifl_hostile_subprocess"}) {
    EXPECT_FALSE(std::filesystem::exists(f)) << f << " was created";
  }

  auto good = runtime_->LoadCode(kGoodProgram, api);
  ASSERT_TRUE(good.has_value()) << good.error().FeedbackText();
  auto plan = (*good)->GroundDetailed({0.1}, 1);
  ASSERT_TRUE(plan.has_value()) << plan.error().FeedbackText();
  ASSERT_EQ(plan->size(), 1u);
  EXPECT_EQ((*plan)[0], (Action{"pick", {0.1, -0.5, 0.02}}));
}

INSTANTIATE_TEST_SUITE_P(Programs, HostileCorpus, ::testing::ValuesIn(Corpus()),
                         [](const auto& test_info) { return test_info.param.stem().string(); });

}  // namespace
}  // namespace ifl::program
