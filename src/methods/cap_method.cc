#include "methods/cap_method.h"

#include <fmt/core.h>

#include <chrono>

#include "agents/policy_writer.h"
#include "ccsp/ccsp_solver.h"
#include "ccsp/gaussian_strategy.h"
#include "core/rng.h"
#include "methods/baseline_episode.h"

namespace ifl::methods {

namespace {

using Clock = std::chrono::steady_clock;

// Loads the policy and calls gen_plan(initial) once. Returns nothing (and fills `check` as a
// program error) when the program fails; an Error is infrastructure.
Result<std::optional<Plan>> GroundPolicy(const agents::PolicyProgram& policy,
                                         const domains::TaskInstance& instance,
                                         program::ProgramRuntime& runtime, std::uint64_t seed,
                                         PlanCheck& check) {
  const auto t0 = Clock::now();
  auto fail = [&](const program::ProgramError& e, std::string_view what) {
    check.outcome = CheckOutcome::kProgramError;
    check.program_error = e;
    check.feedback =
        fmt::format("The program {} ({}):\n{}", what, program::ToString(e.kind), e.FeedbackText());
    check.load_seconds = SecondsSince(t0);
  };
  auto loaded = runtime.LoadCode(policy.runnable_code, instance.MakeProgramApi());
  if (!loaded) {
    if (loaded.error().kind == program::ProgramErrorKind::kInternal) {
      return std::unexpected(loaded.error().ToError().WithContext("sandbox worker"));
    }
    fail(loaded.error(), "could not be loaded");
    return std::optional<Plan>();
  }
  check.domain = (*loaded)->domain();
  auto plan = (*loaded)->GroundDetailed({}, seed);
  check.load_seconds = SecondsSince(t0);
  if (!plan) {
    if (plan.error().kind == program::ProgramErrorKind::kInternal) {
      return std::unexpected(plan.error().ToError().WithContext("sandbox worker"));
    }
    fail(plan.error(), "failed in gen_plan(initial)");
    return std::optional<Plan>();
  }
  if (plan->empty()) {
    check.outcome = CheckOutcome::kProgramError;
    check.feedback = "gen_plan(initial) returned an empty plan.";
    return std::optional<Plan>();
  }
  return std::optional<Plan>(std::move(*plan));
}

}  // namespace

Result<EpisodeOutcome> CapMethod::RunEpisode(const EpisodeSpec& spec, MethodServices& services) {
  Json extra = {{"max_feedback_rounds", 0}, {"gaussian", gaussian_}};
  if (gaussian_) {
    extra["gaussian_max_relative_noise"] = options_.gaussian_max_relative_noise;
  } else {
    extra["ccsp_budget"] = 0;
  }
  IFL_ASSIGN_OR_RETURN(auto episode,
                       BaselineEpisode::Start(spec, services, Name(), options_, std::move(extra)));
  const domains::TaskInstance& instance = episode->instance();
  constexpr int kRound = 0;
  Json round_json = episode->BeginRound(kRound);
  auto policy = agents::WritePolicy(episode->context(), episode->inputs());
  episode->Lap(round_json, "model_seconds");
  if (!policy) return episode->AgentFailure(std::move(round_json), kRound, policy.error());
  const agents::GeneratedProgram shown{policy->reply, policy->code, policy->warnings, {}, {}, {}};
  round_json["program"] = ProgramRecord(shown);
  episode->NoteProgram(kRound, shown);

  PlanCheck check;
  const PlanCheckOptions options = episode->CheckOptions(kRound);
  const std::uint64_t call_seed = Rng::Derive({spec.seed, 0x636170 /* "cap" */}).NextU64();
  IFL_ASSIGN_OR_RETURN(std::optional<Plan> plan,
                       GroundPolicy(*policy, instance, *services.runtime, call_seed, check));
  if (plan) {
    round_json["program"]["plan"] = ifl::ToJson(*plan);
    Plan to_execute = *plan;
    bool twin_passed = false;
    std::string source = "the program's plan";
    if (gaussian_) {
      ccsp::CcspProblem problem;
      problem.make_simulator = [&instance] { return instance.MakeSimulator(); };
      problem.base_plan = *plan;
      ccsp::CcspOptions copt;
      copt.strategy = ccsp::StrategyKind::kGaussian;
      copt.budget = episode->budget();
      copt.threads = std::max(1, options_.threads);
      copt.episode_seed = spec.seed;
      copt.round = kRound;
      copt.on_progress = options.on_progress;
      copt.gaussian.max_relative_noise = options_.gaussian_max_relative_noise;
      copt.gaussian.length_scale =
          instance.info().domain == "drawing" ? ccsp::kDrawingLengthScale : ccsp::kRavenLengthScale;
      copt.gaussian.include_unperturbed = true;  // sample 0 replays the plan as written
      const auto t0 = Clock::now();
      auto solved = ccsp::SolveCcsp(problem, copt);
      check.ccsp_seconds = SecondsSince(t0);
      if (!solved) return std::unexpected(solved.error().WithContext("Gaussian resampling"));
      check.ccsp = std::move(*solved);
      if (check.ccsp->feasible) {
        to_execute = check.ccsp->plan;
        twin_passed = true;
        source = fmt::format("Gaussian sample {}", check.ccsp->solution_index.value_or(0));
      } else {
        source = fmt::format("the program's plan; none of {} Gaussian samples passed the twin",
                             check.ccsp->samples_used);
      }
    }
    IFL_TRY(ExecuteAndJudge(to_execute, instance, options, source, check));
    if (!twin_passed && !check.feedback.empty()) {
      // ExecuteAndJudge's first line says the plan passed the twin; here it did not run there.
      const std::size_t nl = check.feedback.find('\n');
      check.feedback =
          fmt::format("The plan was executed without a simulation check ({}):", source) +
          (nl == std::string::npos ? std::string() : check.feedback.substr(nl));
    }
  }
  episode->Lap(round_json, "check_seconds");
  round_json["check"] = ToJson(check);
  episode->NoteCheck(kRound, check);
  // No feedback: the one round decides the episode.
  auto done = episode->FinishIfDone(round_json, kRound, check, /*max_feedback_rounds=*/0);
  return std::move(*done);
}

}  // namespace ifl::methods
