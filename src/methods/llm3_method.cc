#include "methods/llm3_method.h"

#include <fmt/core.h>

#include <chrono>

#include "agents/action_list_writer.h"
#include "agents/program_diff.h"
#include "ccsp/ccsp_solver.h"
#include "methods/baseline_episode.h"

namespace ifl::methods {

namespace {

// Python's repr of a str (the protocol prints the violation list with Python's repr).
std::string PyRepr(std::string_view s) {
  const bool has_single = s.find('\'') != std::string_view::npos;
  const bool has_double = s.find('"') != std::string_view::npos;
  const char quote = has_single && !has_double ? '"' : '\'';
  std::string out(1, quote);
  for (char c : s) {
    if (c == '\\') {
      out += "\\\\";
    } else if (c == quote) {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  out += quote;
  return out;
}

}  // namespace

Result<PlanCheck> CheckGroundedPlan(const Plan& plan, const domains::TaskInstance& instance,
                                    const PlanCheckOptions& options, Json& twin) {
  PlanCheck check;
  twin = Json::object();
  if (auto valid = instance.ValidatePlan(plan, "gen_plan"); !valid) {
    check.outcome = CheckOutcome::kProgramError;
    check.feedback = fmt::format("The plan is not valid: {}", valid.error().ToString());
    twin = {{"valid", false}, {"error", valid.error().ToString()}};
    return check;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<sim::PlanSimulator> simulator = instance.MakeSimulator();
  const ccsp::SampleOutcome outcome =
      ccsp::EvaluatePlan(*simulator, plan, /*reject_empty_plans=*/true);
  check.ccsp_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Json violations = Json::array();
  for (const Violation& v : outcome.violations) violations.push_back(ifl::ToJson(v));
  twin = {{"valid", true},
          {"feasible", outcome.status == ccsp::SampleStatus::kFeasible},
          {"failing_step", outcome.failing_step},
          {"failing_action", outcome.failing_action},
          {"violations", violations}};
  if (outcome.status == ccsp::SampleStatus::kEmptyPlan) {
    check.outcome = CheckOutcome::kInfeasible;
    check.feedback = "The plan is empty: gen_plan holds no actions.";
    return check;
  }
  if (outcome.status != ccsp::SampleStatus::kFeasible) {
    check.outcome = CheckOutcome::kInfeasible;
    std::string list;
    for (const Violation& v : outcome.violations) {
      list += (list.empty() ? "" : ", ") + PyRepr(v.message);
    }
    check.feedback = fmt::format("Step {}, Action {}, Violations: [{}]", outcome.failing_step,
                                 outcome.failing_action, list);
    if (outcome.failing_step >= 0) {
      check.examples.push_back({plan, outcome.failing_step, outcome.violations});
    }
    return check;
  }
  IFL_TRY(ExecuteAndJudge(plan, instance, options, "your action list", check));
  return check;
}

Result<EpisodeOutcome> Llm3Method::RunEpisode(const EpisodeSpec& spec, MethodServices& services) {
  IFL_ASSIGN_OR_RETURN(
      auto episode, BaselineEpisode::Start(spec, services, Name(), options_, {{"ccsp_budget", 0}}));
  agents::ActionListWriter writer(episode->inputs());
  std::string feedback;
  std::string last_code;
  for (int round = 0;; ++round) {
    Json round_json = episode->BeginRound(round);
    auto list =
        round == 0 ? writer.Write(episode->context()) : writer.Revise(episode->context(), feedback);
    episode->Lap(round_json, "model_seconds");
    if (!list) return episode->AgentFailure(std::move(round_json), round, list.error());
    agents::GeneratedProgram shown{list->reply, list->code, list->warnings, {}, {}, {}};
    if (round > 0) shown.diff = agents::DiffPrograms(last_code, list->code);
    last_code = list->code;
    round_json["program"] = ProgramRecord(shown);
    round_json["program"]["plan"] = ifl::ToJson(list->plan);
    episode->NoteProgram(round, shown);

    Json twin;
    IFL_ASSIGN_OR_RETURN(PlanCheck check, CheckGroundedPlan(list->plan, episode->instance(),
                                                            episode->CheckOptions(round), twin));
    episode->Lap(round_json, "check_seconds");
    round_json["check"] = ToJson(check);
    round_json["check"]["twin_check"] = std::move(twin);
    episode->NoteCheck(round, check);
    if (auto done = episode->FinishIfDone(round_json, round, check, options_.max_feedback_rounds)) {
      return std::move(*done);
    }
    feedback = episode->Feedback(round_json, check, round);
    episode->AddRound(std::move(round_json));
  }
}

}  // namespace ifl::methods
