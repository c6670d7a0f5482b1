// The instruction graph in the paper's node schema (Appendix A.2.1):
//   {"id": "n2", "type": "spatial_relation_reasoning_node", "inputs": ["initial_state"],
//    "output": ...}
// read from a top-level array or {"nodes": [...]} ("input" and "inputs" both accepted, a
// `subgoal` field as in the official prompts), from JSON text, or out of a model's free-text
// reply (a ```json fence or the first balanced JSON value). Errors are located.
#pragma once

#include <string_view>

#include "core/error.h"
#include "core/json.h"
#include "graph/graph_builder.h"
#include "graph/instruction_graph.h"

namespace ifl::graph {

// {"nodes": [...]} in the canonical schema: "inputs", canonical type names, "output" (the
// payload when structured), "subgoal" only when it differs from the output, extra fields kept.
Json GraphToJson(const InstructionGraph& graph);

// Diagnostics are located by a JSON pointer after `source`: "graph#/nodes/2/inputs/0".
Result<BuiltGraph> GraphFromJson(const Json& json, std::string_view source = "graph",
                                 const BuildOptions& options = {});

// JSON syntax errors are located as "<source>:<line>:<column>".
Result<BuiltGraph> ParseGraphJson(std::string_view text, std::string_view source = "graph",
                                  const BuildOptions& options = {});

// Finds the graph in a model's reply. Candidates are the ``` fenced blocks, then balanced
// [...] / {...} spans outside fences. Among candidates that build, the one with the most nodes
// wins (the last on a tie: a revision reply may show the selected nodes, then the whole
// updated graph). If none builds, the error of the last candidate that looked like a graph is
// returned; locations name the candidate's start in the reply ("reply:14:1#/nodes/2") and
// JSON syntax errors their own line and column ("reply:14:7").
Result<BuiltGraph> ParseGraphReply(std::string_view reply, const BuildOptions& options = {});

}  // namespace ifl::graph
