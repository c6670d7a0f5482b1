// The judge model of a free-text goal: it receives the goal and the initial and final state
// text (prompts/roles/goal_judge.md) and must answer a strict JSON verdict
// {"met": bool, "reason": str, "objects": [str, ...]}. A malformed verdict is re-asked once
// (AskParsed); a second malformed one, or a provider error, is a judge error, never a success.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "agents/model_exchange.h"
#include "core/error.h"

namespace ifl::agents {

struct JudgeVerdict {
  bool met = false;
  std::string reason;
  std::vector<std::string> objects;
};

// Parses a strict verdict: one JSON object (optionally inside a ``` fence) with exactly the
// keys met (bool), reason (non-empty string) and objects (array of strings).
Result<JudgeVerdict> ParseJudgeVerdict(std::string_view reply);

struct JudgeRequest {
  std::string goal;
  std::string initial_state;
  std::string final_state;
};

// Asks the judge (role "judge"); every call is appended to context.log.
Result<JudgeVerdict> JudgeGoal(AgentContext& context, const JudgeRequest& request);

}  // namespace ifl::agents
