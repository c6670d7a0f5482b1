#include "agents/code_generator.h"

#include <fmt/core.h>

#include <algorithm>
#include <regex>

#include "agents/prompt_library.h"
#include "agents/thinking.h"
#include "program/code_extraction.h"

namespace ifl::agents {

namespace {

bool Defines(std::string_view code, std::string_view function) {
  const std::regex re(fmt::format(R"((^|\n)def\s+{}\s*\()", function));
  return std::regex_search(code.begin(), code.end(), re);
}

std::string Numbers(const std::vector<int>& ks) {
  std::string out;
  for (int k : ks) out += fmt::format("{}{}", out.empty() ? "" : ", ", k);
  return out;
}

}  // namespace

ReplyParser<GeneratedProgram> ProgramReplyParser(int subgoal_count) {
  return
      [subgoal_count](std::string_view reply) { return ParseProgramReply(reply, subgoal_count); };
}

Result<GeneratedProgram> ParseProgramReply(std::string_view reply, int subgoal_count) {
  const WithoutThinking answer = StripThinking(reply);
  IFL_ASSIGN_OR_RETURN(program::ExtractedCode extracted, program::ExtractProgramCode(answer.text));
  std::vector<std::string> missing;
  if (!Defines(extracted.code, "gen_plan")) missing.push_back("gen_plan(initial, ...)");
  if (!Defines(extracted.code, "gen_domain")) missing.push_back("gen_domain(initial)");
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : " and ") + m;
    return MakeError(ErrorCode::kParse,
                     fmt::format("the code block does not define {} at the top level", list),
                     "reply");
  }
  GeneratedProgram out;
  out.reply = std::string(reply);
  out.code = std::move(extracted.code);
  if (!answer.note.empty()) out.warnings.push_back(answer.note);
  if (!extracted.note.empty()) out.warnings.push_back(extracted.note);
  const std::vector<int> have = SubgoalNumbers(out.code);
  std::vector<int> absent;
  for (int k = 1; k <= subgoal_count; ++k) {
    if (!std::binary_search(have.begin(), have.end(), k)) absent.push_back(k);
  }
  if (!absent.empty()) {
    out.warnings.push_back(fmt::format("no `# Subgoal k` block for subgoal{} {}",
                                       absent.size() == 1 ? "" : "s", Numbers(absent)));
  }
  return out;
}

Result<GeneratedProgram> GenerateProgram(AgentContext& context, const TaskInputs& inputs,
                                         const graph::InstructionGraph& graph) {
  IFL_ASSIGN_OR_RETURN(std::string user,
                       RenderPrompt("roles/code_generator", {{"task_goal", inputs.goal},
                                                             {"initial_state", inputs.state_text},
                                                             {"subgoals", EncodeSubgoals(graph)}}));
  const int count = int(graph.Subgoals().size());
  ReplyParser<GeneratedProgram> parse = [count](std::string_view reply) {
    return ParseProgramReply(reply, count);
  };
  return AskParsed(context, "codegen", "generate", TaskChat(inputs, std::move(user)), parse);
}

Result<GeneratedProgram> RepairProgram(AgentContext& context, const TaskInputs& inputs,
                                       const graph::InstructionGraph& graph,
                                       std::string_view previous_code,
                                       const std::vector<int>& changed) {
  std::string changed_text;
  if (changed.empty()) {
    changed_text =
        "no subgoal text changed; the reasoning refinements listed under the subgoals did, so "
        "update the blocks (and parameter ranges) they concern";
  } else {
    changed_text = fmt::format("subgoal{} {}", changed.size() == 1 ? "" : "s", Numbers(changed));
  }
  std::string previous(previous_code);
  while (!previous.empty() && previous.back() == '\n') previous.pop_back();
  IFL_ASSIGN_OR_RETURN(std::string user,
                       RenderPrompt("roles/code_repair", {{"task_goal", inputs.goal},
                                                          {"initial_state", inputs.state_text},
                                                          {"previous_program", previous},
                                                          {"subgoals", EncodeSubgoals(graph)},
                                                          {"changed_subgoals", changed_text}}));
  const int count = int(graph.Subgoals().size());
  ReplyParser<GeneratedProgram> parse = [count](std::string_view reply) {
    return ParseProgramReply(reply, count);
  };
  IFL_ASSIGN_OR_RETURN(GeneratedProgram out, AskParsed(context, "codegen", "repair",
                                                       TaskChat(inputs, std::move(user)), parse));
  out.diff = DiffPrograms(previous_code, out.code);
  out.requested_blocks = changed;
  for (int k : out.diff->blocks_changed) {
    if (k != 0 && std::find(changed.begin(), changed.end(), k) == changed.end()) {
      out.unrequested_changes.push_back(k);
    }
  }
  return out;
}

}  // namespace ifl::agents
