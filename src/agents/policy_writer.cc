#include "agents/policy_writer.h"

#include <fmt/core.h>

#include <regex>

#include "agents/prompt_library.h"
#include "program/code_extraction.h"

namespace ifl::agents {

Result<PolicyProgram> ParsePolicyReply(std::string_view reply) {
  IFL_ASSIGN_OR_RETURN(program::ExtractedCode extracted, program::ExtractProgramCode(reply));
  const std::string& code = extracted.code;
  // The top-level definition and its parameter list (up to the closing parenthesis).
  static const std::regex kDef(R"((^|\n)def\s+gen_plan\s*\(([^)]*)\))");
  std::smatch m;
  if (!std::regex_search(code, m, kDef)) {
    return MakeError(ErrorCode::kParse,
                     "the code block does not define `gen_plan(initial)` at the top level",
                     "reply");
  }
  int params = 0;
  bool in_param = false;
  for (char c : m[2].str()) {
    if (c == ',') {
      in_param = false;
    } else if (c != ' ' && c != '\t' && c != '\n' && !in_param) {
      in_param = true;
      ++params;
    }
  }
  if (params != 1) {
    return MakeError(ErrorCode::kParse,
                     fmt::format("gen_plan takes {} parameters; it must take the initial state "
                                 "as its only parameter and compute every value itself",
                                 params),
                     "reply");
  }
  static const std::regex kDomain(R"((^|\n)def\s+gen_domain\s*\()");
  PolicyProgram out;
  out.reply = std::string(reply);
  out.code = code;
  if (!extracted.note.empty()) out.warnings.push_back(extracted.note);
  if (std::regex_search(code, kDomain)) {
    out.warnings.push_back("the program defines gen_domain, which Code-as-Policies does not use");
    out.runnable_code = code;
  } else {
    std::string runnable = code;
    while (!runnable.empty() && runnable.back() == '\n') runnable.pop_back();
    // Appended after the model's last line, so the model's line numbers stay valid.
    out.runnable_code = runnable + "\n\n\ndef gen_domain(initial):\n    return {}\n";
  }
  return out;
}

Result<PolicyProgram> WritePolicy(AgentContext& context, const TaskInputs& inputs) {
  IFL_ASSIGN_OR_RETURN(std::string user,
                       RenderPrompt("roles/cap_policy", {{"task_goal", inputs.goal},
                                                         {"initial_state", inputs.state_text}}));
  ReplyParser<PolicyProgram> parse = [](std::string_view reply) { return ParsePolicyReply(reply); };
  return AskParsed(context, kPolicyRole, "write",
                   {llm::Message::System(inputs.preamble), llm::Message::User(std::move(user))},
                   parse);
}

}  // namespace ifl::agents
