// Reads the Constraint Generator's reply: a JSON object {"SymbolicConstraint": "...",
// "Explanation": "..."} (bare, inside a ``` fence, or surrounded by prose), or failing that a
// plain line holding the constraint ("Symbolic constraint: ClearOf(gripper, object_5)").
#pragma once

#include <string>
#include <string_view>

#include "constraints/constraint.h"
#include "core/error.h"

namespace ifl::constraints {

struct ConstraintReply {
  std::string text;         // the constraint as the model wrote it (array items joined by ∧)
  Constraint constraint;    // parsed
  std::string explanation;  // "Explanation"/"Diagnosis" field, or the prose around a plain line
  bool from_json = false;
};

// Errors say what was expected; a constraint that does not parse keeps the parser's location,
// prefixed with where it was found ("SymbolicConstraint:1:17", "reply line 4:9").
Result<ConstraintReply> ParseConstraintReply(std::string_view reply);

}  // namespace ifl::constraints
