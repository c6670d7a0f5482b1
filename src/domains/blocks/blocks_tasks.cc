#include "domains/blocks/blocks_tasks.h"

#include <fmt/format.h>

#include "domains/blocks/goal_checks.h"
#include "domains/blocks/program_api.h"
#include "domains/blocks/scene_generators.h"

namespace ifl::blocks {

namespace {

using domains::Budget;
using domains::Task;

// Protocol §5.2 budgets; the paper uses 1000 samples for every block task.
constexpr Budget kBudget250{250, 1000, 20};
constexpr Budget kBudget1000{1000, 1000, 20};

sim::TwinOptions Options(bool stability_check) {
  sim::TwinOptions o;
  o.stability_check = stability_check;
  return o;
}

}  // namespace

Status ValidateBlocksPlan(const Plan& plan, std::string_view where) {
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const Action& a = plan[i];
    const std::string at = fmt::format("{}[{}]", where, i);
    if (a.name != "pick" && a.name != "place") {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("unknown action '{}' (blocks skills: pick, place)", a.name), at);
    }
    if (a.params.size() != 3) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("{} takes 3 numbers [x, y, z], got {} parameter{}", a.name,
                                   a.params.size(), a.params.size() == 1 ? "" : "s"),
                       at);
    }
    for (std::size_t k = 0; k < 3; ++k) {
      if (!std::holds_alternative<double>(a.params[k])) {
        return MakeError(ErrorCode::kInvalidArgument,
                         fmt::format("{} parameter {} must be a number", a.name, k),
                         fmt::format("{}.params[{}]", at, k));
      }
    }
  }
  return {};
}

std::vector<Task> BlocksTasks() {
  std::vector<Task> tasks{
      {"pyramid", "blocks", "paper", "Stack a pyramid out of any three blocks", kBudget250,
       Options(true), GenerateLineHardScene, CheckPyramid, ValidateBlocksPlan},
      {"line", "blocks", "paper", "Put five blocks in a line flat on the table", kBudget250,
       Options(false), GenerateLineHardScene, CheckLine, ValidateBlocksPlan},
      {"packing", "blocks", "paper",
       "Place all of the blocks within a square region with a width and length of 0.16 in the "
       "center of the table",
       kBudget1000, Options(false), GeneratePackingScene, CheckPacking, ValidateBlocksPlan},
      {"unstack", "blocks", "paper", "Put the green block in the green bowl", kBudget250,
       Options(false), GenerateUnstackScene, CheckUnstack, ValidateBlocksPlan},
      // The hard suite: no protocol numbers exist; they take the paper's budget of 1000.
      {"unstack-deep", "blocks", "hard", "Put the green block in the green bowl", kBudget1000,
       Options(false), GenerateUnstackDeepScene, CheckUnstack, ValidateBlocksPlan},
      {"pyramid-6", "blocks", "hard",
       "Build a pyramid of six blocks: three on the table in a row, each touching or within 1 cm "
       "of the next, two on them each across a pair, one on top across those two",
       kBudget1000, Options(true), GenerateLineHardScene, CheckPyramid6, ValidateBlocksPlan},
      {"tower-4", "blocks", "hard", "Stack four blocks into a single tower", kBudget1000,
       Options(true), GenerateTower4Scene, CheckTower4, ValidateBlocksPlan},
      {"packing-tight", "blocks", "hard",
       "Place all nine blocks inside the 0.14 m square at the centre of the table, in one layer, "
       "flat on the table (no block on another)",
       kBudget1000, Options(false), GeneratePackingTightScene, CheckPackingTight,
       ValidateBlocksPlan},
      {"line-cluttered", "blocks", "hard",
       "Put five blocks in a line along y = -0.5, flat on the table", kBudget1000, Options(false),
       GenerateLineClutteredScene, CheckLineCluttered, ValidateBlocksPlan},
      {"reach-corner", "blocks", "hard",
       "Put the green block flat on the table in its far-left corner, where x = -0.3 and "
       "y = -0.8 meet, its centre within 5 cm of both edges",
       kBudget1000, Options(false), GenerateReachCornerScene, CheckReachCorner, ValidateBlocksPlan},
  };
  for (Task& t : tasks) t.program_api = MakeProgramApi;
  return tasks;
}

}  // namespace ifl::blocks
