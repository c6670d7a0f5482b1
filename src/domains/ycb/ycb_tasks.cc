#include "domains/ycb/ycb_tasks.h"

#include <fmt/format.h>

#include "domains/ycb/program_api.h"
#include "domains/ycb/ycb_goal_checks.h"
#include "domains/ycb/ycb_scenes.h"
#include "domains/ycb/ycb_simulator.h"

namespace ifl::ycb {

Status ValidateYcbPlan(const Plan& plan, std::string_view where) {
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const Action& a = plan[i];
    const std::string at = fmt::format("{}[{}]", where, i);
    if (a.name != "pick" && a.name != "place") {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("unknown action '{}' (YCB skills: pick, place)", a.name), at);
    }
    const bool pick = a.name == "pick";
    const std::size_t arity = pick ? 2 : 3;
    if (a.params.size() != arity) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("{} takes {}, got {} parameter{}", a.name,
                                   pick ? "[object_name, grasp]" : "[object_name, grasp, pose]",
                                   a.params.size(), a.params.size() == 1 ? "" : "s"),
                       at);
    }
    if (!std::holds_alternative<std::string>(a.params[0])) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("{} parameter 0 must be an object name", a.name),
                       at + ".params[0]");
    }
    for (std::size_t k = 1; k < arity; ++k) {
      if (!std::holds_alternative<Pose>(a.params[k])) {
        return MakeError(ErrorCode::kInvalidArgument,
                         fmt::format("{} parameter {} must be a pose ({})", a.name, k,
                                     k == 1 ? "RavenGrasp" : "RavenPose"),
                         fmt::format("{}.params[{}]", at, k));
      }
    }
  }
  return {};
}

std::vector<domains::Task> YcbTasks() {
  // Protocol §5.2 budgets: YCB-Packing 1000, YCB-Stacking 250; the paper uses 1000.
  std::vector<domains::Task> tasks{
      {"ycb-packing",
       "ycb",
       "paper",
       "Place all of the items within 0.06 of the center of the table in a square region",
       {1000, 1000, 20},
       YcbTwinOptions(),
       [](Rng& rng) { return GeneratePackingYcbScene(rng); },
       CheckPackingYcb,
       ValidateYcbPlan},
      {"ycb-stacking",
       "ycb",
       "paper",
       "Stack any object on any other object",
       {250, 1000, 20},
       YcbTwinOptions(),
       [](Rng& rng) { return GenerateStackingYcbScene(rng); },
       CheckStackingYcb,
       ValidateYcbPlan},
  };
  tasks[0].generate_with_geometry = GeneratePackingYcbScene;
  tasks[1].generate_with_geometry = GenerateStackingYcbScene;
  for (domains::Task& t : tasks) {
    t.program_api = MakeProgramApi;
    t.make_simulator = [](std::shared_ptr<const sim::TwinModel> model) {
      return std::unique_ptr<sim::PlanSimulator>(std::make_unique<YcbSimulator>(std::move(model)));
    };
  }
  return tasks;
}

}  // namespace ifl::ycb
