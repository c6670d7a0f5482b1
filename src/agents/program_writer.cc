#include "agents/program_writer.h"

#include "agents/program_diff.h"
#include "agents/prompt_library.h"

namespace ifl::agents {

ProgramWriter::ProgramWriter(const TaskInputs& inputs)
    : inputs_(inputs), chat_(std::string(kRole), inputs.preamble) {}

Result<GeneratedProgram> ProgramWriter::Write(AgentContext& context) {
  IFL_ASSIGN_OR_RETURN(std::string user, RenderPrompt("roles/proc3s_program",
                                                      {{"task_goal", inputs_.goal},
                                                       {"initial_state", inputs_.state_text}}));
  if (!inputs_.scene_pictures.empty()) user += kScenePicturesNote;
  IFL_ASSIGN_OR_RETURN(
      GeneratedProgram out,
      chat_.Ask(context, "write", std::move(user), ProgramReplyParser(), inputs_.scene_pictures));
  last_code_ = out.code;
  return out;
}

Result<GeneratedProgram> ProgramWriter::Revise(AgentContext& context, std::string_view feedback) {
  IFL_ASSIGN_OR_RETURN(std::string user, RenderPrompt("roles/proc3s_feedback",
                                                      {{"feedback", std::string(feedback)}}));
  IFL_ASSIGN_OR_RETURN(GeneratedProgram out,
                       chat_.Ask(context, "revise", std::move(user), ProgramReplyParser()));
  out.diff = DiffPrograms(last_code_, out.code);
  last_code_ = out.code;
  return out;
}

}  // namespace ifl::agents
