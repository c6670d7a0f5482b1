// LLM³'s grounded plan: a ```python block that assigns a literal list of actions to `gen_plan`
// (`gen_plan = [Action("pick", [0.1, -0.5, 0.02]), ...]`). It is parsed here, in C++, and never
// executed; every problem is reported with its line and column so the model can fix it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/action.h"
#include "core/error.h"

namespace ifl::agents {

// The accepted language (a small, safe subset of Python literals):
//   code    := { comment | blank line } "gen_plan" "=" list { comment | blank line }
//   list    := "[" [ action { "," action } [","] ] "]"            (or a tuple in "(...)")
//   action  := "Action" "(" name "," params ")"   (keywords name= / params= allowed)
//   params  := "[" [ param { "," param } [","] ] "]"              (or a tuple)
//   param   := string | number | pose
//   pose    := ("RavenPose" | "RavenGrasp") "(" up to 6 numbers, positional or
//              x= y= z= roll= pitch= yaw= ")"
//   number  := constant arithmetic over literals, "pi", "math.pi", "np.pi" (+ - * / and
//              parentheses): values are fixed, there are no free parameters or variables.
// Errors are kParse with where = "code line L, column C".
Result<Plan> ParseActionList(std::string_view code);

struct ActionListReply {
  std::string reply;
  std::string code;  // the extracted ```python code
  Plan plan;
  std::vector<std::string> warnings;  // extraction notes
};

// Extracts the code of a model reply (program/code_extraction.h) and parses it. Locations
// name the reply line when the code came from a single fenced block.
Result<ActionListReply> ParseActionListReply(std::string_view reply);

}  // namespace ifl::agents
