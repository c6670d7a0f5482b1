// Code-as-Policies' model role (protocol §1.8): one call in which the model writes a single
// function `gen_plan(initial)` that computes the whole plan from the state, with no free
// parameters, no gen_domain and no feedback afterwards. A reply without such a function (or
// whose gen_plan takes more than the state) is re-asked once with the diagnostics.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "agents/model_exchange.h"
#include "agents/planner.h"
#include "core/error.h"

namespace ifl::agents {

inline constexpr std::string_view kPolicyRole = "cap";

struct PolicyProgram {
  std::string reply;
  std::string code;  // as written by the model
  // What the runtime loads: `code` plus an empty `gen_domain`, so the runtime's one
  // program contract (gen_plan + gen_domain) holds and gen_plan is called with the state only.
  std::string runnable_code;
  std::vector<std::string> warnings;
};

Result<PolicyProgram> ParsePolicyReply(std::string_view reply);

// prompts/roles/cap_policy.md in a fresh chat.
Result<PolicyProgram> WritePolicy(AgentContext& context, const TaskInputs& inputs);

}  // namespace ifl::agents
