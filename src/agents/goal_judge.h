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
#include "llm/message.h"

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

// The pictures a VLM judge looks at, in the order the prompt names them.
struct JudgePictures {
  llm::Image before_front, before_top, after_front, after_top;
};

// The VLM goal check (the paper's §B.1.2): the judge (role "judge", purpose "vlm verdict")
// receives the goal, the initial state text (to name the objects) and the four pictures
// (prompts/roles/goal_judge_vlm.md), not the final state text: the verdict comes from the
// pictures. The same strict verdict and one re-ask as JudgeGoal.
Result<JudgeVerdict> JudgeGoalFromPictures(AgentContext& context, const std::string& goal,
                                           const std::string& initial_state,
                                           const JudgePictures& pictures);

}  // namespace ifl::agents
