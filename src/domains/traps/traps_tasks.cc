#include "domains/traps/traps_tasks.h"

#include "domains/blocks/blocks_tasks.h"
#include "domains/blocks/program_api.h"
#include "domains/traps/traps_checks.h"
#include "domains/traps/traps_scenes.h"
#include "domains/ycb/program_api.h"
#include "domains/ycb/ycb_goal_checks.h"
#include "domains/ycb/ycb_scenes.h"
#include "domains/ycb/ycb_simulator.h"
#include "domains/ycb/ycb_tasks.h"

namespace ifl::traps {

namespace {

using domains::Budget;
using domains::Task;

// No protocol numbers exist: the paper's budget of 1000 in both fields, as the hard suite.
constexpr Budget kBudget{1000, 1000, 20};

sim::TwinOptions Options(bool stability_check) {
  sim::TwinOptions o;
  o.stability_check = stability_check;
  return o;
}

}  // namespace

std::vector<Task> TrapsTasks() {
  std::vector<Task> tasks{
      {"far-tower", "blocks", "traps",
       "Stack the four other blocks on the red block, where it stands, into one five-block "
       "tower, each block's centre within 1.5 cm (horizontally) of the red block's",
       kBudget, Options(true), GenerateFarTowerScene, CheckFarTower, blocks::ValidateBlocksPlan},
      {"tight-row", "blocks", "traps", "Put the green block in the green bowl", kBudget,
       Options(false), GenerateTightRowScene, CheckTightRow, blocks::ValidateBlocksPlan},
      {"bowl-pair", "blocks", "traps",
       "Put both blue blocks in the blue bowl; they may rest side by side or one on the other",
       kBudget, Options(true), GenerateBowlPairScene, CheckBowlPair, blocks::ValidateBlocksPlan},
      {"bowl-swap", "blocks", "traps",
       "Put the green block in the green bowl and the red block in the red bowl", kBudget,
       Options(false), GenerateBowlSwapScene, CheckBowlSwap, blocks::ValidateBlocksPlan},
      {"keep-blue", "blocks", "traps",
       "Put the green block in the green bowl without moving the blue blocks", kBudget,
       Options(false), GenerateKeepBlueScene, CheckKeepBlue, blocks::ValidateBlocksPlan},
      {"left-half-empty", "blocks", "traps",
       "Put five blocks in a line flat on the table, and keep the left half of the table "
       "(x < 0) empty: at the end no block may lie there, even partly",
       kBudget, Options(false), GenerateLeftHalfScene, CheckLeftHalfEmpty,
       blocks::ValidateBlocksPlan},
      {"table-only", "blocks", "traps",
       "Stack a pyramid of three blocks (two on the table touching or within 1 cm of each "
       "other, the third resting across both), using only blocks that start on the table: a "
       "block that starts on another block must not be moved",
       kBudget, Options(true), GenerateTableOnlyScene, CheckTableOnly, blocks::ValidateBlocksPlan},
      {"crowded-row", "blocks", "traps",
       "Put the green block in the green bowl, and leave every other block where it stands: at "
       "the end each must be back on the table within 1 cm of where it started",
       kBudget, Options(false), GenerateCrowdedRowScene, CheckCrowdedRow,
       blocks::ValidateBlocksPlan},
  };
  for (Task& t : tasks) t.program_api = blocks::MakeProgramApi;
  // YCB: the ycb-stacking scene and the YCB twin options, skills, API and simulator.
  Task can{"raise-can",
           "ycb",
           "traps",
           "Put the potted meat can on another object, resting on it with its bottom at least "
           "5 cm above the table",
           kBudget,
           ycb::YcbTwinOptions(),
           [](Rng& rng) { return ycb::GenerateStackingYcbScene(rng); },
           CheckRaisedCan,
           ycb::ValidateYcbPlan};
  can.generate_with_geometry = ycb::GenerateStackingYcbScene;
  can.program_api = ycb::MakeProgramApi;
  can.make_simulator = [](std::shared_ptr<const sim::TwinModel> model) {
    return std::unique_ptr<sim::PlanSimulator>(
        std::make_unique<ycb::YcbSimulator>(std::move(model)));
  };
  tasks.push_back(std::move(can));
  return tasks;
}

}  // namespace ifl::traps
