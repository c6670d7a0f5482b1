// The Constraint Generator (paper §3.3): from the goal, the state, the failure feedback, the
// program and the computed diagnostics (failure_diagnostics.h) it asks the model for a
// diagnosis and symbolic constraint(s), parsed into the constraint AST.
#pragma once

#include <string>

#include "agents/model_exchange.h"
#include "agents/planner.h"
#include "constraints/constraint_reply.h"
#include "core/error.h"

namespace ifl::agents {

struct ConstraintInputs {
  std::string program;      // the code that was checked
  std::string feedback;     // what happened (traceback, top violation modes, goal check)
  std::string diagnostics;  // ComputeDiagnostics(...)
};

struct InducedConstraint {
  constraints::ConstraintReply reply;
  std::string printed;  // the normalised constraint text (constraints::Print)
  // What the planner's revision prompt receives: the diagnosis and the constraint.
  std::string ForPlanner() const;
};

Result<InducedConstraint> InduceConstraint(AgentContext& context, const TaskInputs& inputs,
                                           const ConstraintInputs& failure);

}  // namespace ifl::agents
