#include "methods/goal_instance.h"

#include <fmt/format.h>

#include "agents/goal_judge.h"
#include "agents/model_exchange.h"
#include "core/check.h"
#include "domains/blocks/belief_text.h"
#include "domains/object_box.h"
#include "domains/scene_json.h"
#include "llm/message.h"
#include "methods/scene_pictures.h"
#include "render/scene_renderer.h"

namespace ifl::methods {

namespace {

std::uint64_t Fnv1a(std::string_view text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

Json VerdictJson(const constraints::Verdict& v) {
  Json atoms = Json::array();
  for (const constraints::AtomVerdict& a : v.atoms) {
    atoms.push_back({{"atom", a.text},
                     {"truth", std::string(constraints::ToString(a.truth))},
                     {"detail", a.detail},
                     {"where", a.where}});
  }
  return {{"truth", std::string(constraints::ToString(v.truth))},
          {"reason", v.reason},
          {"objects", v.objects},
          {"atoms", std::move(atoms)}};
}

// The final tabletop state as a scene (poses from `state`), for the judge's state text.
sim::Scene SceneAt(const sim::Scene& scene, const sim::WorldState& state) {
  sim::Scene out = scene;
  for (sim::SceneObject& o : out.objects) {
    if (const sim::ObjectState* s = state.Find(o.name)) o.pose = s->pose;
  }
  return out;
}

class GoalInstance final : public domains::TaskInstance {
 public:
  GoalInstance(std::shared_ptr<const domains::TaskInstance> inner, GoalOptions options,
               domains::TaskInfo info)
      : TaskInstance(std::move(info), inner->seed()),
        inner_(std::move(inner)),
        options_(std::move(options)) {
    if (inner_->info().domain != "drawing") {
      auto scene = domains::SceneFromJson(Json::parse(inner_->SceneJson().dump()), "scene");
      IFL_CHECK(scene.has_value(), "the instance's own scene does not load: {}",
                scene.error().ToString());
      truth_ = std::move(*scene);
    }
  }

  std::string StateText() const override { return inner_->StateText(); }
  domains::ProgramApi MakeProgramApi() const override { return inner_->MakeProgramApi(); }
  const sim::Scene* ObservedTabletopScene() const override {
    return inner_->ObservedTabletopScene();
  }
  OrderedJson SceneJson() const override { return inner_->SceneJson(); }
  OrderedJson ObservedSceneJson() const override { return inner_->ObservedSceneJson(); }
  std::unique_ptr<sim::PlanSimulator> MakeSimulator() const override {
    return inner_->MakeSimulator();
  }
  Status ValidatePlan(const Plan& plan, std::string_view where) const override {
    return inner_->ValidatePlan(plan, where);
  }

  Result<domains::Outcome> Execute(const Plan& plan,
                                   const domains::ExecutionRequest& request) const override {
    IFL_ASSIGN_OR_RETURN(domains::Outcome out, inner_->Execute(plan, request));
    const bool vlm = options_.goal_check != GoalCheck::kProgrammatic;
    if (options_.goal.empty() && options_.predicates.empty()) {  // the catalog check
      if (vlm) out.goal = CombineGoalVerdicts(options_.goal_check, out.goal, VlmVerdict(out));
      return out;
    }
    const bool tabletop = truth_.has_value() && out.world_state.has_value();
    std::string initial_text, final_text;
    constraints::WorldView initial, final_view;
    if (tabletop) {
      initial_text = blocks::BeliefText(*truth_);
      final_text = blocks::BeliefText(SceneAt(*truth_, *out.world_state));
      initial = TabletopView(*truth_);
      final_view = TabletopView(*truth_, *out.world_state);
    } else {
      const Json scene = Json::parse(inner_->SceneJson().dump());
      initial_text = scene.dump();
      final_text = out.final_state.dump();
      initial = DrawingView(scene);
      final_view = DrawingView(out.final_state);
    }
    if (options_.goal_check == GoalCheck::kVlm) {
      // The VLM decides; the programmatic verdict is kept when it costs no model call.
      GoalOptions no_judge = options_;
      no_judge.judge = nullptr;
      domains::GoalResult decided =
          JudgeGoal(no_judge, info().goal, &initial, &final_view, initial_text, final_text);
      out.goal = CombineGoalVerdicts(options_.goal_check, std::move(decided), VlmVerdict(out));
      return out;
    }
    out.goal = JudgeGoal(options_, info().goal, &initial, &final_view, initial_text, final_text);
    if (vlm) out.goal = CombineGoalVerdicts(options_.goal_check, out.goal, VlmVerdict(out));
    return out;
  }

  std::unique_ptr<domains::TaskInstance> WithObservationNoise(double stddev,
                                                              Rng& rng) const override {
    std::shared_ptr<const domains::TaskInstance> noisy = inner_->WithObservationNoise(stddev, rng);
    return std::make_unique<GoalInstance>(std::move(noisy), options_, info());
  }

 private:
  domains::GoalResult VlmVerdict(const domains::Outcome& out) const {
    if (!truth_ || !out.world_state) {
      domains::GoalResult none;
      none.judged_by = "vlm";
      none.judge_error = true;
      none.reason = "judge_error: the VLM goal check has no pictures of this domain";
      return none;
    }
    return JudgeGoalByVlm(options_, info().goal, *truth_, *out.world_state);
  }

  std::shared_ptr<const domains::TaskInstance> inner_;
  GoalOptions options_;
  std::optional<sim::Scene> truth_;
};

}  // namespace

std::string_view GoalCheckName(GoalCheck check) {
  switch (check) {
    case GoalCheck::kProgrammatic:
      return "programmatic";
    case GoalCheck::kVlm:
      return "vlm";
    case GoalCheck::kBoth:
      return "both";
  }
  return "programmatic";
}

Result<GoalCheck> ParseGoalCheck(std::string_view text) {
  for (GoalCheck c : {GoalCheck::kProgrammatic, GoalCheck::kVlm, GoalCheck::kBoth}) {
    if (text == GoalCheckName(c)) return c;
  }
  return MakeError(ErrorCode::kInvalidArgument,
                   fmt::format("unknown goal check '{}' (programmatic, vlm or both)", text));
}

bool ChangesGoal(const GoalOptions& options) {
  return !options.goal.empty() || !options.predicates.empty() || !options.name.empty() ||
         options.budget.has_value() || options.goal_check != GoalCheck::kProgrammatic;
}

std::unique_ptr<domains::TaskInstance> WithGoal(std::unique_ptr<domains::TaskInstance> inner,
                                                GoalOptions options) {
  domains::TaskInfo info = inner->info();
  if (!options.goal.empty() && options.goal != info.goal) {
    info.goal = options.goal;
  } else {
    options.goal.clear();  // the catalog's own goal keeps the catalog check
  }
  if (options.budget) info.budget = *options.budget;
  if (!options.name.empty()) {
    info.name = options.name;
  } else if (!options.goal.empty() || !options.predicates.empty()) {
    std::string identity = info.goal;
    for (const constraints::Formula& f : options.predicates) identity += "\n" + f.text;
    info.name = fmt::format("{}~goal-{:08x}", info.name, Fnv1a(identity) & 0xffffffffULL);
  }
  return std::make_unique<GoalInstance>(std::move(inner), std::move(options), std::move(info));
}

constraints::WorldView TabletopView(const sim::Scene& scene) {
  constraints::WorldView view;
  view.points["table_center"] = Vec3(0.0, (sim::kTableYMin + sim::kTableYMax) / 2, sim::kTableTopZ);
  view.table_z = sim::kTableTopZ;
  for (const sim::SceneObject& o : scene.objects) {
    const domains::ObjectBox box = domains::BoxOf(scene, o.kind, o.pose);
    view.objects.push_back(constraints::ObjectView{o.name, std::string(sim::ObjectKindName(o.kind)),
                                                   o.color, box.center, box.half_extents,
                                                   std::nullopt});
  }
  return view;
}

constraints::WorldView TabletopView(const sim::Scene& scene, const sim::WorldState& state) {
  constraints::WorldView view = TabletopView(scene);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const sim::ObjectState* s = state.Find(scene.objects[i].name);
    if (s == nullptr) continue;
    const domains::ObjectBox box = domains::BoxOf(scene, scene.objects[i].kind, s->pose);
    view.objects[i].center = box.center;
    view.objects[i].half_extents = box.half_extents;
    view.objects[i].speed = s->linear_velocity.norm();
  }
  view.held = state.held;
  return view;
}

constraints::WorldView DrawingView(const Json& turtle_state) {
  constraints::WorldView view;
  if (!turtle_state.is_object()) return view;
  if (auto it = turtle_state.find("obstacles"); it != turtle_state.end() && it->is_array()) {
    for (const Json& o : *it) {
      const double r = o.value("radius", 0.0);
      view.objects.push_back(constraints::ObjectView{
          o.value("name", ""), "obstacle", o.value("color", ""),
          Vec3(o.value("x_pos", 0.0), o.value("y_pos", 0.0), 0.0), Vec3(r, r, 0.0), std::nullopt});
    }
  }
  if (auto it = turtle_state.find("drawn_lines"); it != turtle_state.end() && it->is_array()) {
    for (const Json& l : *it) {
      if (!l.is_array() || l.size() != 4) continue;
      view.lines.push_back({Vec3(l[0].get<double>(), l[1].get<double>(), 0),
                            Vec3(l[2].get<double>(), l[3].get<double>(), 0)});
    }
  }
  return view;
}

namespace {

// The judge's calls: the judge model at temperature 0 with the episode's judge seed, logged.
agents::AgentContext JudgeContext(const GoalOptions& options,
                                  std::vector<agents::ModelExchange>& log) {
  agents::AgentContext context;
  context.provider = options.judge.get();
  context.options.temperature = 0.0;
  context.options.seed = static_cast<std::int64_t>(options.judge_seed);
  context.log = &log;
  return context;
}

Json ExchangesJson(const std::vector<agents::ModelExchange>& log) {
  Json exchanges = Json::array();
  for (const agents::ModelExchange& e : log) exchanges.push_back(agents::ToJson(e));
  return exchanges;
}

}  // namespace

domains::GoalResult JudgeGoal(const GoalOptions& options, const std::string& goal,
                              const constraints::WorldView* initial,
                              const constraints::WorldView* final_view,
                              const std::string& initial_text, const std::string& final_text) {
  domains::GoalResult result;
  Json details = Json::object();
  std::string unchecked;
  if (!options.predicates.empty()) {
    if (final_view != nullptr) {
      constraints::EvaluationContext context;
      context.state = final_view;
      context.initial = initial;
      const constraints::Verdict v = constraints::EvaluateAll(options.predicates, context);
      details["predicates"] = VerdictJson(v);
      if (v.truth != constraints::Truth::kNotCheckable) {
        result.met = v.truth == constraints::Truth::kTrue;
        result.reason = v.reason;
        result.judged_by = "predicates";
        result.details = std::move(details);
        return result;
      }
      unchecked = v.reason;
    } else {
      unchecked = "the goal predicates have no state to read";
      details["predicates"] = {{"truth", "not checkable"}, {"reason", unchecked}};
    }
  }
  if (!options.judge) {
    result.judged_by = "none";
    result.reason = unchecked.empty()
                        ? "no verdict: no goal check, no predicates and no judge (--judge none)"
                        : fmt::format("no verdict: {}; no judge (--judge none)", unchecked);
    details["final_state"] = final_text;
    result.details = std::move(details);
    return result;
  }
  std::vector<agents::ModelExchange> log;
  agents::AgentContext context = JudgeContext(options, log);
  auto verdict = agents::JudgeGoal(context, {goal, initial_text, final_text});
  Json exchanges = ExchangesJson(log);
  details["judge"] = {{"spec", options.judge_spec}, {"exchanges", std::move(exchanges)}};
  result.judged_by = "judge";
  if (!verdict) {
    result.met = false;
    result.judge_error = true;
    result.reason = fmt::format("judge_error: {}", verdict.error().ToString());
  } else {
    result.met = verdict->met;
    result.reason = verdict->reason;
    details["judge"]["verdict"] = {
        {"met", verdict->met}, {"reason", verdict->reason}, {"objects", verdict->objects}};
  }
  if (!unchecked.empty()) details["judge"]["why"] = unchecked;
  result.details = std::move(details);
  return result;
}

namespace {

Result<agents::JudgePictures> RenderJudgePictures(const sim::Scene& scene,
                                                  const sim::WorldState& final_state) {
  const sim::WorldState states[] = {render::InitialState(scene), final_state};
  IFL_ASSIGN_OR_RETURN(std::vector<llm::Image> p, ScenePictures(scene, states));
  return agents::JudgePictures{p[0], p[1], p[2], p[3]};
}

Json VerdictSummary(const domains::GoalResult& g) {
  Json j = {{"met", g.met}, {"reason", g.reason}, {"judged_by", g.judged_by}};
  if (g.judge_error) j["judge_error"] = true;
  return j;
}

}  // namespace

domains::GoalResult JudgeGoalByVlm(const GoalOptions& options, const std::string& goal,
                                   const sim::Scene& scene, const sim::WorldState& final_state) {
  domains::GoalResult result;
  result.judged_by = "vlm";
  Json details = {{"spec", options.judge_spec}};
  auto fail = [&](std::string why) {
    result.met = false;
    result.judge_error = true;
    result.reason = "judge_error: " + why;
    result.details = std::move(details);
    return result;
  };
  if (!options.judge) return fail("the VLM goal check needs a judge model (--judge none given)");
  auto pictures = RenderJudgePictures(scene, final_state);
  if (!pictures) return fail("no pictures: " + pictures.error().ToString());
  std::vector<agents::ModelExchange> log;
  agents::AgentContext context = JudgeContext(options, log);
  auto verdict = agents::JudgeGoalFromPictures(context, goal, blocks::BeliefText(scene), *pictures);
  Json exchanges = ExchangesJson(log);
  details["exchanges"] = std::move(exchanges);
  if (!verdict) return fail(verdict.error().ToString());
  result.met = verdict->met;
  result.reason = verdict->reason;
  details["verdict"] = {
      {"met", verdict->met}, {"reason", verdict->reason}, {"objects", verdict->objects}};
  result.details = std::move(details);
  return result;
}

domains::GoalResult CombineGoalVerdicts(GoalCheck check, domains::GoalResult decided,
                                        domains::GoalResult vlm) {
  Json verdicts = Json::object();
  const bool programmatic = decided.judged_by != "none";
  if (programmatic) verdicts["programmatic"] = VerdictSummary(decided);
  verdicts["vlm"] = VerdictSummary(vlm);
  if (programmatic && !vlm.judge_error) verdicts["agree"] = decided.met == vlm.met;
  domains::GoalResult out = check == GoalCheck::kVlm ? vlm : decided;
  Json details = out.details.is_object() ? out.details : Json::object();
  if (check == GoalCheck::kVlm) {
    if (decided.details.is_object()) details["programmatic"] = decided.details;
  } else {
    details["vlm"] = vlm.details;
  }
  details["verdicts"] = std::move(verdicts);
  out.details = std::move(details);
  return out;
}

}  // namespace ifl::methods
