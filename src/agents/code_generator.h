// The Code Generator (paper §3.2, eq. 3): turns the encoded subgoals into a program
// (gen_plan/gen_domain) with one `# Subgoal k` block per subgoal; on repair it gets its
// previous program and the changed subgoals and is asked to change only those blocks. The
// reply must hold a ```python block defining both functions, otherwise it is re-asked once.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "agents/model_exchange.h"
#include "agents/planner.h"
#include "agents/program_diff.h"
#include "core/error.h"

namespace ifl::agents {

struct GeneratedProgram {
  std::string reply;
  std::string code;
  std::vector<std::string> warnings;  // missing `# Subgoal k` markers, extraction notes
  // Repair only: the diff against the previous program, the blocks it was asked to change
  // and the blocks it changed without being asked.
  std::optional<ProgramDiff> diff;
  std::vector<int> requested_blocks;
  std::vector<int> unrequested_changes;
};

// Checks a reply: a code block exists and defines gen_plan and gen_domain.
Result<GeneratedProgram> ParseProgramReply(std::string_view reply, int subgoal_count);
// ParseProgramReply as a reply parser for ChatSession / Ask (for programs without subgoal
// markers: subgoal_count 0).
ReplyParser<GeneratedProgram> ProgramReplyParser(int subgoal_count = 0);

Result<GeneratedProgram> GenerateProgram(AgentContext& context, const TaskInputs& inputs,
                                         const graph::InstructionGraph& graph);
// `changed` are the subgoal numbers (1-based, in `graph`) to rewrite.
Result<GeneratedProgram> RepairProgram(AgentContext& context, const TaskInputs& inputs,
                                       const graph::InstructionGraph& graph,
                                       std::string_view previous_code,
                                       const std::vector<int>& changed);

}  // namespace ifl::agents
