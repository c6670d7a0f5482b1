// Builds an InstructionGraph from node specifications and validates it with located
// diagnostics (JSON path and node id) worded so they can be sent back to a model: ids unique,
// types known (near-miss spellings normalised with a warning), inputs resolvable to a source,
// an earlier node or an earlier node's named output, outputs present, the graph acyclic.
#pragma once

#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "graph/instruction_graph.h"

namespace ifl::graph {

// A node as read (from JSON or code), before validation.
struct NodeSpec {
  std::string id;
  std::string type;                 // as written
  std::vector<std::string> inputs;  // as written
  std::string output;
  Json payload;         // structured output or null
  std::string subgoal;  // may be empty
  Json extra;           // other fields (object or null)
  std::string where;    // location for diagnostics, e.g. "graph#/nodes/2"; default "nodes[i]"
};

struct Diagnostic {
  enum class Severity { kError, kWarning };
  Severity severity = Severity::kError;
  std::string where;    // "reply:12:3", "graph#/nodes/2/inputs/1", "nodes[2].inputs[1]"
  std::string node_id;  // empty when not about one node
  std::string message;

  bool IsError() const { return severity == Severity::kError; }
  // "graph#/nodes/2/inputs/1 (node n3): input \"n9\" ..." with "warning: " for warnings.
  std::string ToString() const;
};

struct BuildOptions {
  // The paper's schema lets inputs point only to earlier nodes. With this set, later nodes are
  // accepted as long as the graph stays acyclic (a cycle is then reported with its path).
  bool allow_forward_references = false;
};

struct BuiltGraph {
  InstructionGraph graph;
  std::vector<Diagnostic> warnings;
};

class GraphBuilder {
 public:
  explicit GraphBuilder(BuildOptions options = {}) : options_(options) {}

  GraphBuilder& Add(NodeSpec spec);
  // A planning node with the default inputs ["goal", "initial_state"].
  GraphBuilder& AddAction(std::string id, std::string subgoal,
                          std::vector<std::string> inputs = {"goal", "initial_state"});
  // A diagnostic found while reading (a field of the wrong type), reported with the rest.
  GraphBuilder& Report(Diagnostic diagnostic);

  // All errors and warnings, in node order.
  std::vector<Diagnostic> Validate() const;

  // The graph, or an error whose message lists every problem, one per line
  // ("instruction graph has 2 errors:\n- ...") and whose `where` is `source`.
  Result<BuiltGraph> Build(std::string_view source = "graph") const;

 private:
  struct Outcome {
    InstructionGraph graph;
    std::vector<Diagnostic> diagnostics;
  };
  Outcome Run() const;

  BuildOptions options_;
  std::vector<NodeSpec> specs_;
  std::vector<Diagnostic> reported_;
};

}  // namespace ifl::graph
