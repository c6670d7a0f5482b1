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

// The largest constraint the reader accepts (a longer one is an error fit for a re-ask).
inline constexpr std::size_t kMaxConstraintAtoms = 64;
inline constexpr std::size_t kMaxConstraintBytes = 8192;

// Errors say what was expected; an empty interval with constant ends ("∈ [0.04, 0]") and a
// constraint over the size limits are errors too; a constraint that does not parse keeps the
// parser's location, prefixed with where it was found ("SymbolicConstraint:1:17", "reply line
// 4:9").
Result<ConstraintReply> ParseConstraintReply(std::string_view reply);

}  // namespace ifl::constraints
