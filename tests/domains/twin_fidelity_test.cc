// Twin fidelity against PRoC3S's own verdicts (issue 17): the 150 plans of
// tests/data/twin_oracle/cases.json (copied from ../shared/data/proc3s-twin-oracle, see its
// README.md) run through our twin with the case's catalog task options, compared on
//   - feasibility (some step violates or none does), and
//   - the first failing step and the kinds of its violations (collision, IK, unstable, bounds).
// Every disagreement must be listed in tests/data/twin_oracle/known_differences.json with the
// README's class and a reason; an unlisted disagreement fails, and so does a listed case that
// now agrees (the file stays true). Agreement is printed over all cases and over the cases that
// are not deliberate differences (classes 2, 3, 7), where the targets apply.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/check.h"
#include "core/json.h"
#include "domains/scene_json.h"
#include "domains/task_registry.h"
#include "sim/twin.h"

namespace ifl {
namespace {

const std::string kDir = std::string(IFL_SOURCE_DIR) + "/tests/data/twin_oracle";

// The violation kinds compared, from PRoC3S's strings and from ours.
std::string KindOf(const std::string& message) {
  if (message.find("Collision detected") != std::string::npos) return "collision";
  if (message == "IK Failure") return "ik";
  if (message == "Unstable placement") return "unstable";
  if (message.find("TABLE_BOUNDS") != std::string::npos) return "bounds";
  return "other:" + message;
}

struct Verdict {
  int step = -1;  // first failing step, -1 = feasible
  std::set<std::string> kinds;
  std::vector<std::string> messages;
  bool feasible() const { return step < 0; }
  std::string ToString() const {
    if (feasible()) return "feasible";
    return fmt::format("step {}: {}", step, fmt::join(messages, " | "));
  }
};

struct Case {
  std::string task, scene;
  Plan plan;
  Verdict proc3s;
};

std::vector<Case> LoadCases() {
  auto j = ReadJsonFile(kDir + "/cases.json");
  IFL_CHECK(j.has_value(), "{}", j.error().ToString());
  std::vector<Case> cases;
  for (const auto& c : (*j)["cases"]) {
    Case k;
    k.task = c["task"];
    k.scene = c["scene"];
    auto plan = PlanFromJson(c["plan"], "cases.json");
    IFL_CHECK(plan.has_value(), "{}", plan.error().ToString());
    k.plan = *plan;
    const auto& steps = c["proc3s_step_violations"];
    for (std::size_t i = 0; i < steps.size(); ++i) {
      if (steps[i].empty()) continue;
      k.proc3s.step = static_cast<int>(i);
      for (const auto& m : steps[i]) {
        k.proc3s.messages.push_back(m);
        k.proc3s.kinds.insert(KindOf(m));
      }
      break;
    }
    cases.push_back(std::move(k));
  }
  return cases;
}

struct Known {
  int klass = 0;
  std::string reason;
};

std::map<int, Known> LoadKnown() {
  auto j = ReadJsonFile(kDir + "/known_differences.json");
  IFL_CHECK(j.has_value(), "{}", j.error().ToString());
  std::map<int, Known> known;
  for (const auto& d : (*j)["differences"]) {
    known[d["case"].get<int>()] = {d["class"].get<int>(), d["reason"].get<std::string>()};
  }
  return known;
}

bool Deliberate(int klass) { return klass == 2 || klass == 3 || klass == 7; }

using ModelCache = std::map<std::string, std::shared_ptr<const sim::TwinModel>>;

// The case's plan on a Twin over a model for `use` (the planning one unless told); `final_state`
// receives the state after the last simulated step.
Verdict RunOurs(const Case& c, ModelCache& cache, sim::PhysicsUse use = sim::PhysicsUse::kPlanning,
                sim::WorldState* final_state = nullptr) {
  const domains::Task* task = domains::FindTask(c.task);
  IFL_CHECK(task != nullptr, "unknown task {}", c.task);
  auto& model = cache[fmt::format("{}/{}/{}", c.task, c.scene, static_cast<int>(use))];
  if (model == nullptr) {
    auto scene = domains::LoadSceneFile(kDir + "/" + c.scene);
    IFL_CHECK(scene.has_value(), "{}", scene.error().ToString());
    auto built = sim::TwinModel::Build(*scene, task->twin_options, use);
    IFL_CHECK(built.has_value(), "{}", built.error().ToString());
    model = *built;
  }
  sim::Twin twin(model);
  twin.Reset();
  Verdict v;
  for (std::size_t i = 0; i < c.plan.size(); ++i) {
    const auto violations = twin.Step(c.plan[i], static_cast<int>(i));
    if (violations.empty()) continue;
    v.step = static_cast<int>(i);
    for (const auto& x : violations) {
      v.messages.push_back(x.message);
      v.kinds.insert(KindOf(x.message));
    }
    break;
  }
  if (final_state != nullptr) *final_state = twin.State();
  return v;
}

TEST(TwinFidelityTest, AgreesWithProc3sVerdictsExceptKnownDifferences) {
  const std::vector<Case> cases = LoadCases();
  ASSERT_EQ(cases.size(), 150u);
  const std::map<int, Known> known = LoadKnown();
  ModelCache cache;
  int feas_all = 0, step_all = 0, n_rest = 0, feas_rest = 0, step_rest = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const Verdict ours = RunOurs(c, cache);
    const bool feas = ours.feasible() == c.proc3s.feasible();
    const bool step = feas && ours.step == c.proc3s.step && ours.kinds == c.proc3s.kinds;
    feas_all += feas;
    step_all += step;
    const auto k = known.find(static_cast<int>(i));
    const bool deliberate = k != known.end() && Deliberate(k->second.klass);
    if (!deliberate) {
      ++n_rest;
      feas_rest += feas;
      step_rest += step;
    }
    const std::string what = fmt::format("case {} ({}, {}): PRoC3S {} / ours {}", i, c.task,
                                         c.scene, c.proc3s.ToString(), ours.ToString());
    if (!step) {
      EXPECT_TRUE(k != known.end()) << "unexplained disagreement, " << what;
    } else {
      EXPECT_TRUE(k == known.end()) << "listed as a known difference but agrees, " << what;
    }
  }
  for (const auto& [i, k] : known) {
    EXPECT_TRUE(i >= 0 && i < static_cast<int>(cases.size())) << "known difference " << i;
    EXPECT_TRUE(k.klass >= 1 && k.klass <= 7) << "case " << i << ": class " << k.klass;
    EXPECT_FALSE(k.reason.empty()) << "case " << i << " needs a reason";
  }
  const auto pct = [](int a, int n) { return n == 0 ? 100.0 : 100.0 * a / n; };
  fmt::print(
      "twin fidelity: all {} cases: feasibility {:.1f} %, step+kind {:.1f} %; excluding {} "
      "deliberate differences ({} cases): feasibility {:.1f} %, step+kind {:.1f} %\n",
      cases.size(), pct(feas_all, static_cast<int>(cases.size())),
      pct(step_all, static_cast<int>(cases.size())), static_cast<int>(cases.size()) - n_rest,
      n_rest, pct(feas_rest, n_rest), pct(step_rest, n_rest));
  EXPECT_GE(pct(feas_rest, n_rest), 98.0);
  EXPECT_GE(pct(step_rest, n_rest), 95.0);
}

// The planning twin computes with MuJoCo's sparse constraint Jacobian, execution with the
// dense one (sim::PhysicsUse): the same equations, different round-off. No verdict of the 150
// plans may depend on which one is used, and the round-off must really differ in some of them
// (else this compares nothing).
TEST(TwinFidelityTest, PlanningAndExecutionJacobiansGiveTheSameVerdicts) {
  const std::vector<Case> cases = LoadCases();
  ModelCache cache;
  int differing_states = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    sim::WorldState planning, execution;
    const Verdict p = RunOurs(cases[i], cache, sim::PhysicsUse::kPlanning, &planning);
    const Verdict e = RunOurs(cases[i], cache, sim::PhysicsUse::kExecution, &execution);
    EXPECT_EQ(p.step, e.step) << "case " << i;
    EXPECT_EQ(p.messages, e.messages)
        << "case " << i << ": planning " << p.ToString() << " / execution " << e.ToString();
    bool same = planning.objects.size() == execution.objects.size();
    for (std::size_t k = 0; same && k < planning.objects.size(); ++k) {
      same = planning.objects[k].pose == execution.objects[k].pose;
    }
    differing_states += !same;
  }
  fmt::print("planning vs execution Jacobian: {} of {} final states differ in round-off\n",
             differing_states, cases.size());
  EXPECT_GT(differing_states, 0);
}

}  // namespace
}  // namespace ifl
