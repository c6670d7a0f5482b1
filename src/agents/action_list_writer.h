// LLM³'s model role (protocol §1.7): in one cumulative chat the model writes a grounded plan,
// a literal `gen_plan = [Action(...), ...]` list with no free parameters (action_list.h), and
// after a failed check it is sent the checker's report and writes the complete list again.
// A list that does not parse is re-asked once with its line/column diagnostics.
#pragma once

#include <string_view>

#include "agents/action_list.h"
#include "agents/chat_session.h"
#include "agents/planner.h"
#include "core/error.h"

namespace ifl::agents {

class ActionListWriter {
 public:
  static constexpr std::string_view kRole = "llm3";

  explicit ActionListWriter(const TaskInputs& inputs);

  // Round 0: the goal and the state (prompts/roles/llm3_plan.md).
  Result<ActionListReply> Write(AgentContext& context);
  // Later rounds: the checker's report (prompts/roles/llm3_feedback.md).
  Result<ActionListReply> Revise(AgentContext& context, std::string_view feedback);

  const ChatSession& chat() const { return chat_; }

 private:
  TaskInputs inputs_;
  ChatSession chat_;
};

}  // namespace ifl::agents
