// Progress callbacks of an episode, for the CLI's readable trace (text_trace.h) and tests.
// Every callback has an empty default; all are called on the episode's thread, except
// OnCcspProgress, which CCSP calls (serialised) from its worker threads.
#pragma once

#include <string_view>

#include "agents/code_generator.h"
#include "agents/constraint_generator.h"
#include "ccsp/ccsp_options.h"
#include "graph/graph_diff.h"
#include "graph/instruction_graph.h"
#include "methods/method.h"
#include "methods/plan_check.h"

namespace ifl::methods {

class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual void OnEpisodeStart(const EpisodeSpec& /*spec*/, std::string_view /*method*/) {}
  virtual void OnRoundStart(int /*round*/) {}
  // `diff` is null in round 0.
  virtual void OnGraph(int /*round*/, const graph::InstructionGraph& /*graph*/,
                       const graph::GraphDiff* /*diff*/) {}
  virtual void OnProgram(int /*round*/, const agents::GeneratedProgram& /*program*/) {}
  virtual void OnCcspProgress(const ccsp::CcspProgress& /*progress*/) {}
  virtual void OnCheck(int /*round*/, const PlanCheck& /*check*/) {}
  virtual void OnConstraint(int /*round*/, const agents::InducedConstraint& /*constraint*/) {}
  virtual void OnNote(std::string_view /*text*/) {}
  virtual void OnResult(const EpisodeOutcome& /*outcome*/) {}
};

}  // namespace ifl::methods
