// The Code Generator without an instruction graph, for the "InstructFlow w/o Planner"
// ablation (paper Table 2): it writes gen_plan/gen_domain straight from the goal and the state,
// and repairs its previous program from the Constraint Generator's diagnosis and constraints,
// which go into the repair prompt directly instead of through a revised graph.
#pragma once

#include <string_view>

#include "agents/code_generator.h"
#include "agents/model_exchange.h"
#include "agents/planner.h"
#include "core/error.h"

namespace ifl::agents {

// prompts/roles/code_generator_direct.md (role "codegen", purpose "generate").
Result<GeneratedProgram> GenerateProgramDirect(AgentContext& context, const TaskInputs& inputs);

// prompts/roles/code_repair_constraint.md (role "codegen", purpose "repair"); `constraint` is
// InducedConstraint::ForPlanner(). The result's diff is against `previous_code`.
Result<GeneratedProgram> RepairProgramFromConstraint(AgentContext& context,
                                                     const TaskInputs& inputs,
                                                     std::string_view previous_code,
                                                     std::string_view constraint);

}  // namespace ifl::agents
