#include "agents/action_list_writer.h"

#include "agents/prompt_library.h"

namespace ifl::agents {

namespace {
ReplyParser<ActionListReply> ActionListParser() {
  return [](std::string_view reply) { return ParseActionListReply(reply); };
}
}  // namespace

ActionListWriter::ActionListWriter(const TaskInputs& inputs)
    : inputs_(inputs), chat_(std::string(kRole), inputs.preamble) {}

Result<ActionListReply> ActionListWriter::Write(AgentContext& context) {
  IFL_ASSIGN_OR_RETURN(std::string user,
                       RenderPrompt("roles/llm3_plan", {{"task_goal", inputs_.goal},
                                                        {"initial_state", inputs_.state_text}}));
  return chat_.Ask(context, "write", std::move(user), ActionListParser());
}

Result<ActionListReply> ActionListWriter::Revise(AgentContext& context, std::string_view feedback) {
  IFL_ASSIGN_OR_RETURN(std::string user,
                       RenderPrompt("roles/llm3_feedback", {{"feedback", std::string(feedback)}}));
  return chat_.Ask(context, "revise", std::move(user), ActionListParser());
}

}  // namespace ifl::agents
