#include "agents/direct_code_generator.h"

#include "agents/program_diff.h"
#include "agents/prompt_library.h"

namespace ifl::agents {

Result<GeneratedProgram> GenerateProgramDirect(AgentContext& context, const TaskInputs& inputs) {
  IFL_ASSIGN_OR_RETURN(std::string user, RenderPrompt("roles/code_generator_direct",
                                                      {{"task_goal", inputs.goal},
                                                       {"initial_state", inputs.state_text}}));
  return AskParsed(context, "codegen", "generate", TaskChat(inputs, std::move(user)),
                   ProgramReplyParser());
}

Result<GeneratedProgram> RepairProgramFromConstraint(AgentContext& context,
                                                     const TaskInputs& inputs,
                                                     std::string_view previous_code,
                                                     std::string_view constraint) {
  std::string previous(previous_code);
  while (!previous.empty() && previous.back() == '\n') previous.pop_back();
  IFL_ASSIGN_OR_RETURN(std::string user,
                       RenderPrompt("roles/code_repair_constraint",
                                    {{"task_goal", inputs.goal},
                                     {"initial_state", inputs.state_text},
                                     {"previous_program", previous},
                                     {"symbolic_constraint", std::string(constraint)}}));
  IFL_ASSIGN_OR_RETURN(GeneratedProgram out,
                       AskParsed(context, "codegen", "repair", TaskChat(inputs, std::move(user)),
                                 ProgramReplyParser()));
  out.diff = DiffPrograms(previous_code, out.code);
  for (int k : out.diff->blocks_changed) {
    if (k != 0) out.unrequested_changes.push_back(k);
  }
  return out;
}

}  // namespace ifl::agents
