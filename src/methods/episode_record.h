// The episode record: one JSON file per episode (schema in docs/episode-record.md), written
// atomically. Helpers shared by every method: the graph of a round, the file name, and the
// list of required fields a complete record has (checked by the tests and `run`).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "graph/graph_diff.h"
#include "graph/instruction_graph.h"

namespace ifl::methods {

inline constexpr std::string_view kEpisodeSchema = "instructflow.episode/1";

// {"nodes": [...], "dot": "...", "subgoals": [...], "diff": {...} | null}
Json GraphRecord(const graph::InstructionGraph& graph, const graph::GraphDiff* diff);
Json ToJson(const graph::GraphDiff& diff);

// "<method>-<task>-seed<seed>.json"
std::string EpisodeFileName(std::string_view method, std::string_view task, std::uint64_t seed);

// Whether the method's rounds record an instruction graph (InstructFlow and its
// no-constraints ablation; not PRoC3S, LLM³, CaP or the no-planner ablation).
bool HasPlanner(std::string_view method);

// The JSON paths of required fields that are missing or of the wrong type ("rounds[1].program").
std::vector<std::string> MissingRecordFields(const Json& record);

// Writes `record` to dir/EpisodeFileName(...) (creating dir); returns the path.
Result<std::filesystem::path> WriteEpisodeRecord(const Json& record,
                                                 const std::filesystem::path& dir);

}  // namespace ifl::methods
