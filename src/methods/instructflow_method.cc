#include "methods/instructflow_method.h"

#include <fmt/core.h>

#include <chrono>

#include "agents/code_generator.h"
#include "agents/constraint_generator.h"
#include "agents/failure_diagnostics.h"
#include "agents/prompt_library.h"
#include "ccsp/guided_strategy.h"
#include "constraints/printer.h"
#include "constraints/vocabulary.h"
#include "core/check.h"
#include "graph/graph_diff.h"
#include "methods/baseline_episode.h"
#include "methods/constraint_evidence.h"
#include "methods/episode_observer.h"
#include "methods/episode_record.h"
#include "methods/episode_recorder.h"
#include "methods/plan_check.h"
#include "methods/task_inputs.h"

namespace ifl::methods {

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

InstructFlowMethod::InstructFlowMethod(InstructFlowOptions options) : options_(options) {
  name_ = options_.guided ? "instructflow-guided" : "instructflow";
  const ccsp::StrategyKind default_sampler =
      options_.guided ? ccsp::StrategyKind::kGuided : ccsp::StrategyKind::kRejection;
  if (options_.sampler != default_sampler) {
    name_ += fmt::format("~sampler={}", ccsp::SamplerName(options_.sampler));
  }
}

Result<EpisodeOutcome> InstructFlowMethod::RunEpisode(const EpisodeSpec& spec,
                                                      MethodServices& services) {
  IFL_CHECK(spec.instance != nullptr && services.provider != nullptr && services.runtime != nullptr,
            "RunEpisode needs a task instance, a provider and a runtime");
  const domains::TaskInstance& instance = *spec.instance;
  EpisodeObserver* observer = services.observer;
  if (observer != nullptr) observer->OnEpisodeStart(spec, Name());

  const domains::ProgramApi api = instance.MakeProgramApi();
  IFL_ASSIGN_OR_RETURN(const agents::TaskInputs inputs, MakeTaskInputs(instance, api));
  const std::int64_t budget =
      options_.budget > 0 ? options_.budget : instance.info().budget.paper_samples;
  EpisodeRecorder recorder(spec, Name(), *services.provider,
                           {{"max_feedback_rounds", options_.max_feedback_rounds},
                            {"reasoning", agents::ToString(options_.reasoning)},
                            {"ccsp_budget", budget},
                            {"ccsp_threads", options_.threads},
                            {"sampler", ccsp::SamplerName(options_.sampler)},
                            {"temperature", options_.temperature}});
  agents::AgentContext context = recorder.MakeContext(services.provider, options_.temperature);

  auto finish = [&](bool success, std::string status, int rounds, std::string reason) {
    return recorder.Finish(success, std::move(status), rounds, std::move(reason), observer);
  };
  auto agent_failure = [&](Json& round_json, int round, const Error& error) {
    round_json["error"] = error.ToString();
    recorder.AddRound(std::move(round_json));
    const bool parse = error.code == ErrorCode::kParse;
    return finish(false, parse ? "agent_error" : "llm_error", round, error.ToString());
  };

  graph::InstructionGraph graph;
  std::string code;
  std::string constraint_text;
  const bool guided_sampling = options_.sampler == ccsp::StrategyKind::kGuided ||
                               options_.sampler == ccsp::StrategyKind::kCem;
  ccsp::GuidanceOptions guidance;  // the evidence-backed constraints of earlier rounds
  std::vector<std::string> object_names;
  guidance.initial = InitialView(instance);
  guidance.robot = RobotOf(instance);
  for (const constraints::ObjectView& o : guidance.initial.objects) object_names.push_back(o.name);
  for (int round = 0;; ++round) {
    context.round = round;
    if (observer != nullptr) observer->OnRoundStart(round);
    Json round_json = {{"round", round}};
    Json timings = Json::object();

    // Planner.
    auto t0 = Clock::now();
    Result<agents::PlannerResult> planned =
        round == 0
            ? agents::ConstructGraph(context, inputs)
            : agents::ReviseGraph(context, inputs, graph, constraint_text, options_.reasoning);
    timings["planner_seconds"] = SecondsSince(t0);
    round_json["timings"] = timings;
    if (!planned) return agent_failure(round_json, round, planned.error());
    std::optional<graph::GraphDiff> diff;
    if (round > 0) diff = graph::Diff(graph, planned->graph);
    graph = std::move(planned->graph);
    round_json["graph"] = GraphRecord(graph, diff ? &*diff : nullptr);
    Json warnings = Json::array();
    for (const auto& w : planned->warnings) warnings.push_back(w.ToString());
    round_json["graph"]["warnings"] = warnings;
    round_json["graph"]["computed_nodes"] = planned->computed_nodes;
    if (observer != nullptr) observer->OnGraph(round, graph, diff ? &*diff : nullptr);

    // Code generator.
    t0 = Clock::now();
    Result<agents::GeneratedProgram> program =
        round == 0 ? agents::GenerateProgram(context, inputs, graph)
                   : agents::RepairProgram(context, inputs, graph, code,
                                           diff ? diff->rewritten_subgoals : std::vector<int>{});
    timings["codegen_seconds"] = SecondsSince(t0);
    round_json["timings"] = timings;
    if (!program) return agent_failure(round_json, round, program.error());
    code = program->code;
    Json program_json = {{"code", code}, {"warnings", program->warnings}};
    if (program->diff) {
      program_json["diff"] = agents::ToJson(*program->diff);
      program_json["lines_changed"] = program->diff->lines_changed();
      program_json["requested_blocks"] = program->requested_blocks;
      program_json["unrequested_changes"] = program->unrequested_changes;
    }
    round_json["program"] = std::move(program_json);
    if (observer != nullptr) observer->OnProgram(round, *program);

    // Check: sandbox load, CCSP, execution, goal.
    PlanCheckOptions check_options;
    check_options.budget = budget;
    check_options.threads = options_.threads;
    check_options.ground_batch = options_.ground_batch;
    check_options.episode_seed = spec.seed;
    check_options.round = std::uint64_t(round);
    check_options.keep_samples = true;  // the evidence check of the induced constraint
    check_options.strategy = guided_sampling ? options_.sampler : ccsp::StrategyKind::kRejection;
    check_options.guidance = guidance;
    if (observer != nullptr) {
      check_options.on_progress = [observer](const ccsp::CcspProgress& p) {
        observer->OnCcspProgress(p);
      };
    }
    t0 = Clock::now();
    IFL_ASSIGN_OR_RETURN(PlanCheck check,
                         CheckProgram(code, instance, *services.runtime, check_options));
    timings["check_seconds"] = SecondsSince(t0);
    round_json["check"] = ToJson(check);
    round_json["timings"] = timings;
    if (observer != nullptr) observer->OnCheck(round, check);
    if (check.outcome == CheckOutcome::kSuccess) {
      recorder.AddRound(std::move(round_json));
      return finish(true, "success", round,
                    fmt::format("goal met in round {}: {}", round, check.goal->reason));
    }
    if (round >= options_.max_feedback_rounds) {
      recorder.AddRound(std::move(round_json));
      return finish(
          false, "failure", round,
          fmt::format("no success within {} feedback round{}; last check: {}",
                      options_.max_feedback_rounds, options_.max_feedback_rounds == 1 ? "" : "s",
                      ToString(check.outcome)));
    }

    // Constraint generator.
    const ConstraintInputs shown = ShownFailureTexts(inputs, check, services, round, round_json);
    t0 = Clock::now();
    auto constraint =
        agents::InduceConstraint(context, inputs, {code, shown.feedback, shown.diagnostics});
    timings["constraints_seconds"] = SecondsSince(t0);
    round_json["timings"] = timings;
    if (!constraint) return agent_failure(round_json, round, constraint.error());
    round_json["constraint"] = ConstraintRecord(*constraint);
    constraint_text = constraint->ForPlanner();
    if (observer != nullptr) observer->OnConstraint(round, *constraint);

    // Evidence check of the constraint on this round's samples and executed trace.
    const auto roles = RolesFromDiagnosis(
        constraint->reply.explanation + "\n" + constraint->reply.text, object_names);
    const std::vector<ConstraintEvidence> evidence =
        CheckEvidence(constraint->reply.constraint, constraint->reply.text, check, instance, roles);
    Json evidence_json = Json::array();
    for (const ConstraintEvidence& e : evidence) evidence_json.push_back(ToJson(e));
    round_json["constraint"]["evidence"] = std::move(evidence_json);
    round_json["constraint"]["roles"] = roles;
    const std::string evidence_text = EvidenceText(evidence);
    if (observer != nullptr && !evidence_text.empty()) observer->OnNote(evidence_text);
    if (options_.guided) constraint_text += evidence_text;
    // What guides the next rounds' sampling: the atoms the evidence did not contradict and that
    // hold on every checkable passing sample.
    for (std::size_t k = 0; k < evidence.size(); ++k) {
      const ConstraintEvidence& e = evidence[k];
      if (e.contradicted || e.passing_holds < e.passing_checked) continue;
      guidance.constraints.push_back(
          constraints::FormulaOf(constraints::Constraint{{constraint->reply.constraint.atoms[k]}},
                                 e.constraint, fmt::format("round {} constraint", round)));
    }
    for (const auto& [role, object] : roles) guidance.roles.emplace(role, object);
    recorder.AddRound(std::move(round_json));
  }
}

}  // namespace ifl::methods
