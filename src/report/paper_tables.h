// The paper's tables from a set of episode summaries: Table 1 (success by task × method),
// Table 2 (InstructFlow and its ablations), Table 3 (success under pose noise), Table 4
// (success under incorrect / incomplete feedback), Table 6 (feedback rounds, mean ± std),
// Table 7 (wall-clock latency, mean ± std), and cost tables separating model time from the
// rest. Every table but 3 and 4 is computed from the clean episodes only.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/error.h"
#include "eval/episode_summary.h"
#include "report/paper_table.h"

namespace ifl::report {

// Success rate per task × method for every method that is not an ablation nor run with vision.
PaperTable Table1Success(std::span<const eval::EpisodeSummary> episodes);
// Success rate of "instructflow" and every "instructflow-no-*" ablation.
PaperTable Table2Ablations(std::span<const eval::EpisodeSummary> episodes);
// Success rate under pose noise: columns are the tasks run with a sigma > 0 (and no feedback
// noise); per method, a "No noise" row (its clean episodes) then one row per sigma, with the
// average drop from the clean row (mean over tasks of the difference in success rate).
PaperTable Table3PoseNoise(std::span<const eval::EpisodeSummary> episodes);
// The same for feedback noise (sigma 0): "Ideal feedback", "Incorrect feedback",
// "Incomplete feedback" rows per method.
PaperTable Table4FeedbackNoise(std::span<const eval::EpisodeSummary> episodes);
// Table 5: success with and without the initial-scene picture (--vision): every method run
// with vision ("M~vision") and its plain counterpart, one row each.
PaperTable Table5Vision(std::span<const eval::EpisodeSummary> episodes);
// The VLM goal check's agreement with the programmatic check (--goal-check vlm|both): per
// task × method, the executions both judged and how many they agreed on.
PaperTable VlmAgreement(std::span<const eval::EpisodeSummary> episodes);
// Feedback rounds per episode (mean ± std) per task × method, every method.
PaperTable Table6FeedbackRounds(std::span<const eval::EpisodeSummary> episodes);
// Wall-clock seconds per episode (mean ± std) per task × method, every method.
PaperTable Table7Latency(std::span<const eval::EpisodeSummary> episodes);
// Cost tables (mean ± std per episode, task × method): "model-time" (seconds waiting for
// the model), "other-time" (wall − model: sandbox, CCSP, twin, bookkeeping), "model-calls",
// "tokens" (prompt + completion), "ccsp-samples", "ccsp-time".
Result<PaperTable> CostTable(std::span<const eval::EpisodeSummary> episodes, std::string_view id);

// The tables named by `ids`: "1", "2", "3", "4", "5", "6", "7", "vlm", a cost table id, "paper"
// (1, 2, 3, 4, 6, 7, and 5 and vlm when the episodes have any), "costs" (every cost table) or
// "all". An unknown id is an error listing the valid ones.
Result<std::vector<PaperTable>> BuildTables(std::span<const eval::EpisodeSummary> episodes,
                                            const std::vector<std::string>& ids);

}  // namespace ifl::report
