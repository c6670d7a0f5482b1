// PRoC3S's model role (protocol §1.6): in one cumulative chat the model writes a program
// (gen_plan with free parameters plus gen_domain) from the goal and the state; after every
// failed check it is sent what the system observed and writes the complete program again.
// Unlike the protocol, nothing carries over between programs: each one is loaded on its own,
// so a reply that drops gen_domain is malformed (and re-asked), not silently completed.
#pragma once

#include <string_view>

#include "agents/chat_session.h"
#include "agents/code_generator.h"
#include "agents/planner.h"
#include "core/error.h"

namespace ifl::agents {

class ProgramWriter {
 public:
  static constexpr std::string_view kRole = "proc3s";

  explicit ProgramWriter(const TaskInputs& inputs);

  // Round 0: the goal and the state (prompts/roles/proc3s_program.md).
  Result<GeneratedProgram> Write(AgentContext& context);
  // Later rounds: the feedback of the last check (prompts/roles/proc3s_feedback.md). The
  // result's diff is against the previous program.
  Result<GeneratedProgram> Revise(AgentContext& context, std::string_view feedback);

  const ChatSession& chat() const { return chat_; }

 private:
  TaskInputs inputs_;
  ChatSession chat_;
  std::string last_code_;
};

}  // namespace ifl::agents
