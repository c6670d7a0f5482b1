// Programs a careless or hostile model writes that the runtime must answer precisely: state
// kept between calls, output printed before an exception, text that is not valid UTF-8, a
// program too large to load.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "program/code_extraction.h"
#include "program/python_program.h"
#include "test_scene.h"

namespace ifl::program {
namespace {

using ::testing::HasSubstr;

class BadProgram : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { runtime_ = new ProgramRuntime(testing::TestOptions()); }
  static void TearDownTestSuite() {
    delete runtime_;
    runtime_ = nullptr;
  }
  static std::unique_ptr<PythonProgram> Load(const std::string& code) {
    auto p = runtime_->LoadCode(code, testing::UnstackApi());
    EXPECT_TRUE(p.has_value()) << p.error().FeedbackText();
    return p ? std::move(*p) : nullptr;
  }
  static ProgramRuntime* runtime_;
};
ProgramRuntime* BadProgram::runtime_ = nullptr;

std::string LastLine(const std::string& text) {
  std::string_view t = text;
  while (t.ends_with('\n')) t.remove_suffix(1);
  return std::string(t.substr(t.find_last_of('\n') + 1));
}

TEST_F(BadProgram, ModuleStateIsResetBeforeEveryCall) {
  // A counter, a list and a dict mixed into the result: without the reset every call of a
  // worker would see the calls before it, so results would depend on --threads and --batch.
  auto p = Load(R"(COUNT = 0
SEEN = []
CACHE = {"k": 1.0}
def gen_plan(initial, x):
    global COUNT
    COUNT += 1
    SEEN.append(x)
    CACHE["k"] += 1.0
    CACHE["new"] = 2.0
    return [Action("pick", [x + COUNT + len(SEEN) * 10 + CACHE["k"] * 100 + len(CACHE) * 1000])]
def gen_domain(initial):
    return {"x": ContinuousSampler(0, 0.1)}
)");
  ASSERT_NE(p, nullptr);
  const Action expected{"pick", {0.05 + 1 + 10 + 200 + 2000}};
  for (int i = 0; i < 3; ++i) {
    auto one = p->GroundDetailed({0.05}, 7);
    ASSERT_TRUE(one.has_value()) << one.error().FeedbackText();
    EXPECT_EQ((*one)[0], expected) << "call " << i;
  }
  auto batch = p->GroundBatchDetailed({{0.05}, {0.05}, {0.05}}, {1, 2, 3});
  for (const auto& r : batch) {
    ASSERT_TRUE(r.has_value()) << r.error().FeedbackText();
    EXPECT_EQ((*r)[0], expected);
  }
}

TEST_F(BadProgram, StateIsAlsoResetAfterACallThatRaised) {
  auto p = Load(R"(CALLS = []
def gen_plan(initial, x):
    CALLS.append(x)
    if len(CALLS) > 1:
        raise RuntimeError("saw an earlier call")
    if x > 0.5:
        raise ValueError("too far")
    return [Action("pick", [x])]
def gen_domain(initial):
    return {"x": ContinuousSampler(0, 1)}
)");
  ASSERT_NE(p, nullptr);
  auto batch = p->GroundBatchDetailed({{0.9}, {0.1}, {0.2}}, {1, 2, 3});
  ASSERT_FALSE(batch[0].has_value());
  EXPECT_THAT(batch[0].error().message, HasSubstr("too far"));
  EXPECT_TRUE(batch[1].has_value()) << batch[1].error().FeedbackText();
  EXPECT_TRUE(batch[2].has_value()) << batch[2].error().FeedbackText();
}

TEST_F(BadProgram, TheExceptionAndNotAPrintedLineEndsTheFailureText) {
  auto p = Load(R"(def gen_plan(initial, x):
    print("computing the plan")
    print("all good so far")
    raise ValueError("x is out of reach")
def gen_domain(initial):
    return {"x": ContinuousSampler(0, 1)}
)");
  ASSERT_NE(p, nullptr);
  auto r = p->GroundDetailed({0.5}, 0);
  ASSERT_FALSE(r.has_value());
  const std::string text = r.error().FeedbackText();
  EXPECT_EQ(LastLine(text), "ValueError: x is out of reach") << text;
  EXPECT_THAT(text, HasSubstr("The program printed:\ncomputing the plan\nall good so far\n"));
  EXPECT_EQ(LastLine(r.error().ToError().message), "ValueError: x is out of reach");
}

TEST_F(BadProgram, ALoneSurrogateIsABadReturnOrAnExceptionWithItsTraceback) {
  auto p = Load(R"(def gen_plan(initial, x):
    if x > 0.5:
        raise ValueError("bad name \ud800 here")
    return [Action("pick\udc00", [x])]
def gen_domain(initial):
    return {"x": ContinuousSampler(0, 1)}
)");
  ASSERT_NE(p, nullptr);
  auto name = p->GroundDetailed({0.1}, 0);
  ASSERT_FALSE(name.has_value());
  EXPECT_EQ(name.error().kind, ProgramErrorKind::kBadReturn);
  EXPECT_THAT(name.error().message, HasSubstr("action 0 has a name that is not valid UTF-8"));
  auto raised = p->GroundDetailed({0.9}, 0);
  ASSERT_FALSE(raised.has_value());
  EXPECT_EQ(raised.error().kind, ProgramErrorKind::kException);
  EXPECT_EQ(raised.error().line, 3);
  EXPECT_THAT(raised.error().traceback, HasSubstr("File \"<program>\", line 3, in gen_plan"));
  EXPECT_THAT(raised.error().message, HasSubstr("ValueError: bad name \\ud800 here"));
}

TEST_F(BadProgram, AProgramOverTheSizeLimitIsRefusedBeforeLoading) {
  std::string code =
      "def gen_plan(initial):\n    return []\ndef gen_domain(initial):\n"
      "    return {}\n";
  code += "# " + std::string(kMaxProgramBytes, 'x') + "\n";
  auto p = runtime_->LoadCode(code, testing::UnstackApi());
  ASSERT_FALSE(p.has_value());
  EXPECT_EQ(p.error().kind, ProgramErrorKind::kInvalid);
  EXPECT_THAT(p.error().message, HasSubstr("the limit is 1048576"));
}

}  // namespace
}  // namespace ifl::program
