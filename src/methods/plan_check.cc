#include "methods/plan_check.h"

#include <fmt/core.h>

#include <chrono>
#include <deque>

#include "ccsp/ccsp_solver.h"
#include "ccsp/parameter_sampling.h"
#include "ccsp/violation_mode.h"
#include "core/check.h"
#include "core/rng.h"
#include "methods/constraint_evidence.h"

namespace ifl::methods {

std::string_view ToString(CheckOutcome outcome) {
  switch (outcome) {
    case CheckOutcome::kSuccess:
      return "success";
    case CheckOutcome::kProgramError:
      return "program_error";
    case CheckOutcome::kInfeasible:
      return "infeasible";
    case CheckOutcome::kGoalNotMet:
      return "goal_not_met";
  }
  return "unknown";
}

agents::FailureKind PlanCheck::failure_kind() const {
  switch (outcome) {
    case CheckOutcome::kInfeasible:
      return agents::FailureKind::kInfeasible;
    case CheckOutcome::kGoalNotMet:
      return agents::FailureKind::kGoalNotMet;
    default:
      return agents::FailureKind::kProgramError;
  }
}

namespace {

using Clock = std::chrono::steady_clock;

// Draws fresh samples (their own stream) until each of the top violation modes has one
// failing plan that shows it, or the attempts run out.
std::vector<agents::FailureExample> FindExamples(program::Grounder& grounder,
                                                 const domains::TaskInstance& instance,
                                                 const ccsp::CcspResult& result,
                                                 const PlanCheckOptions& options) {
  std::vector<std::string> wanted;
  for (const auto& mode : result.modes) {
    if (mode.kind != ccsp::ModeKind::kViolation) continue;
    if (int(wanted.size()) >= options.examples) break;
    wanted.push_back(mode.Text());
  }
  std::vector<agents::FailureExample> found(wanted.size());
  std::vector<bool> have(wanted.size(), false);
  std::size_t missing = wanted.size();
  if (missing == 0) return {};
  std::unique_ptr<sim::PlanSimulator> simulator = instance.MakeSimulator();
  // Grasps drawn by GraspSampler(object) come from the simulator's grasp source, as in CCSP.
  sim::GraspSource* grasps = simulator->grasp_source();
  if (grasps == nullptr && ccsp::NeedsGraspSource(grounder.domain())) return {};
  Rng rng = Rng::Derive({options.episode_seed, options.round, 0x6578616d706c65 /* "example" */});
  constexpr int kAttempts = 64;
  for (int i = 0; i < kAttempts && missing > 0; ++i) {
    program::ParameterVector values = ccsp::DrawParameters(grounder.domain(), rng, grasps).values;
    auto plan = grounder.Ground(values, std::uint64_t(i));
    if (!plan) continue;
    ccsp::SampleOutcome outcome = ccsp::EvaluatePlan(*simulator, *plan, true);
    if (outcome.failing_step < 0 || outcome.violations.empty()) continue;
    const std::string text = ccsp::ViolationModeText(outcome.failing_step, outcome.failing_action,
                                                     outcome.violations.front().message);
    for (std::size_t k = 0; k < wanted.size(); ++k) {
      if (have[k] || wanted[k] != text) continue;
      found[k] = {*plan, outcome.failing_step, outcome.violations};
      have[k] = true;
      --missing;
    }
  }
  std::vector<agents::FailureExample> out;
  for (std::size_t k = 0; k < found.size(); ++k) {
    if (have[k]) out.push_back(std::move(found[k]));
  }
  return out;
}

std::string PlanText(const Plan& plan) {
  std::string out;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    out += fmt::format("  {}: {}\n", i, plan[i].ToString());
  }
  return out;
}

}  // namespace

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Result<PlanCheck> CheckProgram(std::string_view code, const domains::TaskInstance& instance,
                               program::ProgramRuntime& runtime, const PlanCheckOptions& options) {
  PlanCheck check;
  const int threads = std::max(1, options.threads);
  const domains::ProgramApi api = instance.MakeProgramApi();

  // Load one program per CCSP worker; the first load's error is the program's error.
  auto t0 = Clock::now();
  auto programs = std::make_shared<std::deque<std::unique_ptr<program::PythonProgram>>>();
  for (int i = 0; i < threads; ++i) {
    auto loaded = runtime.LoadCode(std::string(code), api);
    if (!loaded) {
      if (loaded.error().kind == program::ProgramErrorKind::kInternal) {
        return std::unexpected(loaded.error().ToError().WithContext("sandbox worker"));
      }
      check.load_seconds = SecondsSince(t0);
      check.outcome = CheckOutcome::kProgramError;
      check.program_error = loaded.error();
      check.feedback =
          fmt::format("The program could not be loaded ({}):\n{}",
                      program::ToString(loaded.error().kind), loaded.error().FeedbackText());
      return check;
    }
    programs->push_back(std::move(*loaded));
  }
  check.load_seconds = SecondsSince(t0);
  check.domain = programs->front()->domain();
  // Kept for the example search after CCSP (the workers' grounders are consumed).
  std::unique_ptr<program::PythonProgram> probe;
  if (auto loaded = runtime.LoadCode(std::string(code), api)) probe = std::move(*loaded);

  ccsp::CcspProblem problem;
  problem.make_simulator = [&instance] { return instance.MakeSimulator(); };
  problem.make_grounder = [programs]() -> std::unique_ptr<program::Grounder> {
    IFL_CHECK(!programs->empty(), "more CCSP workers than loaded programs");
    auto p = std::move(programs->front());
    programs->pop_front();
    return p;
  };
  ccsp::CcspOptions copt;
  copt.strategy = options.strategy;
  copt.guidance = options.guidance;
  if (copt.guidance.robot == nullptr) copt.guidance.robot = RobotOf(instance);
  if (copt.guidance.initial.objects.empty() && copt.guidance.initial.lines.empty()) {
    copt.guidance.initial = InitialView(instance);
  }
  copt.keep_samples = options.keep_samples;
  copt.budget = options.budget;
  copt.threads = threads;
  copt.episode_seed = options.episode_seed;
  copt.round = options.round;
  copt.ground_batch = options.ground_batch;
  copt.top_k = 2;
  copt.on_progress = options.on_progress;
  t0 = Clock::now();
  auto solved = ccsp::SolveCcsp(problem, copt);
  check.ccsp_seconds = SecondsSince(t0);
  if (!solved) {
    check.outcome = CheckOutcome::kProgramError;
    check.feedback =
        fmt::format("The program's parameter domain is unusable: {}", solved.error().ToString());
    return check;
  }
  check.ccsp = std::move(*solved);
  const ccsp::CcspResult& result = *check.ccsp;
  if (!result.feasible) {
    const bool program_error =
        !result.stopped.empty() ||
        (!result.modes.empty() && result.modes.front().kind == ccsp::ModeKind::kProgramError);
    check.outcome = program_error ? CheckOutcome::kProgramError : CheckOutcome::kInfeasible;
    if (!result.stopped.empty()) {
      check.feedback = result.Feedback();  // one program error, not a sampling report
      return check;
    }
    check.feedback = fmt::format(
        "The sampler tried {} parameter combinations from gen_domain; none gave a plan that "
        "passes the simulation checks. The most frequent failures:\n{}",
        result.samples_used, result.Feedback());
    if (probe) check.examples = FindExamples(*probe, instance, result, options);
    return check;
  }
  IFL_TRY(ExecuteAndJudge(result.plan, instance, options,
                          fmt::format("sample {}", result.solution_index.value_or(0)), check));
  return check;
}

Status ExecuteAndJudge(const Plan& plan, const domains::TaskInstance& instance,
                       const PlanCheckOptions& options, std::string_view solution_text,
                       PlanCheck& check) {
  check.executed_plan = plan;
  const auto cap = std::size_t(std::max(0, instance.info().budget.max_env_steps));
  if (check.executed_plan.size() > cap) {
    check.executed_plan.resize(cap);
    check.truncated = true;
  }
  const auto t0 = Clock::now();
  domains::ExecutionRequest request;
  request.seed = Rng::Derive({options.episode_seed, options.round}).NextU64();
  auto executed = instance.Execute(check.executed_plan, request);
  check.execute_seconds = SecondsSince(t0);
  if (!executed) return std::unexpected(executed.error().WithContext("executing the found plan"));
  check.execution = std::move(*executed);
  check.goal = check.execution->goal;
  std::string violations;
  int first_step = -1;
  for (std::size_t i = 0; i < check.execution->step_violations.size(); ++i) {
    for (const Violation& v : check.execution->step_violations[i]) {
      violations += fmt::format("  Step {}, Action {}, Violation: {}\n", i,
                                check.executed_plan[i].name, v.message);
      if (first_step < 0) first_step = int(i);
    }
  }
  if (check.goal->met && violations.empty()) {
    check.outcome = CheckOutcome::kSuccess;
    check.feedback.clear();
    return {};
  }
  check.outcome = CheckOutcome::kGoalNotMet;
  check.feedback = fmt::format("A plan passed the simulation checks ({}) and was executed:\n{}",
                               solution_text, PlanText(check.executed_plan));
  if (check.truncated) {
    check.feedback +=
        fmt::format("Only the first {} actions were executed (the task's limit).\n", cap);
  }
  if (!violations.empty()) check.feedback += "During execution:\n" + violations;
  check.feedback +=
      fmt::format("Goal check: {}: {}", check.goal->met ? "met" : "not met", check.goal->reason);
  if (first_step >= 0) {
    check.examples.push_back({check.executed_plan, first_step,
                              check.execution->step_violations[std::size_t(first_step)]});
  }
  return {};
}

Json ToJson(const program::ProgramError& e) {
  return {{"kind", program::ToString(e.kind)},
          {"message", e.message},
          {"traceback", e.traceback},
          {"line", e.line}};
}

Json ToJson(const PlanCheck& c) {
  Json j;
  j["outcome"] = ToString(c.outcome);
  j["program_error"] = c.program_error ? ToJson(*c.program_error) : Json(nullptr);
  Json domain = Json::array();
  for (const auto& p : c.domain) domain.push_back(p.name);
  j["parameters"] = domain;
  j["ccsp"] = c.ccsp ? ccsp::ToJson(*c.ccsp) : Json(nullptr);
  if (c.execution) {
    Json steps = Json::array();
    for (const auto& vs : c.execution->step_violations) {
      Json step = Json::array();
      for (const auto& v : vs) step.push_back(ifl::ToJson(v));
      steps.push_back(std::move(step));
    }
    j["execution"] = {{"plan", ifl::ToJson(c.executed_plan)},
                      {"truncated", c.truncated},
                      {"step_violations", steps},
                      {"final_state", c.execution->final_state}};
  } else {
    j["execution"] = nullptr;
  }
  if (c.goal) {
    j["goal"] = {
        {"met", c.goal->met}, {"reason", c.goal->reason}, {"judged_by", c.goal->judged_by}};
    if (c.goal->judge_error) j["goal"]["judge_error"] = true;
    if (!c.goal->details.is_null()) j["goal"]["details"] = c.goal->details;
  } else {
    j["goal"] = nullptr;
  }
  Json examples = Json::array();
  for (const auto& e : c.examples) {
    Json vs = Json::array();
    for (const auto& v : e.violations) vs.push_back(ifl::ToJson(v));
    examples.push_back({{"plan", ifl::ToJson(e.plan)}, {"step", e.step}, {"violations", vs}});
  }
  j["failure_examples"] = examples;
  j["feedback"] = c.feedback;
  j["seconds"] = {
      {"load", c.load_seconds}, {"ccsp", c.ccsp_seconds}, {"execute", c.execute_seconds}};
  return j;
}

}  // namespace ifl::methods
