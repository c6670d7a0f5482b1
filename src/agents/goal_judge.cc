#include "agents/goal_judge.h"

#include <fmt/format.h>

#include <cctype>

#include "agents/prompt_library.h"
#include "core/json.h"

namespace ifl::agents {

namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())) != 0) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())) != 0) s.remove_suffix(1);
  return s;
}

Error VerdictError(std::string message) {
  return Error{ErrorCode::kParse, std::move(message), "judge reply"};
}

}  // namespace

Result<JudgeVerdict> ParseJudgeVerdict(std::string_view reply) {
  std::string_view text = Trim(reply);
  if (text.starts_with("```")) {
    const std::size_t nl = text.find('\n');
    const std::size_t close = text.rfind("```");
    if (nl == std::string_view::npos || close <= nl) {
      return std::unexpected(VerdictError("unterminated ``` fence"));
    }
    text = Trim(text.substr(nl + 1, close - nl - 1));
  }
  auto j = ParseJson(text, "judge reply");
  if (!j) {
    return std::unexpected(VerdictError(
        fmt::format("the verdict must be exactly one JSON object: {}", j.error().message)));
  }
  if (!j->is_object()) return std::unexpected(VerdictError("the verdict must be a JSON object"));
  for (const auto& [key, value] : j->items()) {
    if (key != "met" && key != "reason" && key != "objects") {
      return std::unexpected(VerdictError(
          fmt::format("unexpected key '{}' (the keys are met, reason, objects)", key)));
    }
  }
  JudgeVerdict v;
  if (!j->contains("met") || !(*j)["met"].is_boolean()) {
    return std::unexpected(VerdictError("'met' must be true or false"));
  }
  v.met = (*j)["met"].get<bool>();
  if (!j->contains("reason") || !(*j)["reason"].is_string() ||
      Trim((*j)["reason"].get<std::string>()).empty()) {
    return std::unexpected(VerdictError("'reason' must be a non-empty string"));
  }
  v.reason = (*j)["reason"].get<std::string>();
  if (!j->contains("objects") || !(*j)["objects"].is_array()) {
    return std::unexpected(VerdictError("'objects' must be an array of object names"));
  }
  for (const Json& o : (*j)["objects"]) {
    if (!o.is_string()) return std::unexpected(VerdictError("'objects' must hold strings"));
    v.objects.push_back(o.get<std::string>());
  }
  return v;
}

Result<JudgeVerdict> JudgeGoal(AgentContext& context, const JudgeRequest& request) {
  IFL_ASSIGN_OR_RETURN(std::string prompt,
                       RenderPrompt("roles/goal_judge", {{"goal", request.goal},
                                                         {"initial_state", request.initial_state},
                                                         {"final_state", request.final_state}}));
  std::vector<llm::Message> messages{llm::Message::User(std::move(prompt))};
  return AskParsed<JudgeVerdict>(context, "judge", "verdict", std::move(messages),
                                 ReplyParser<JudgeVerdict>(ParseJudgeVerdict));
}

Result<JudgeVerdict> JudgeGoalFromPictures(AgentContext& context, const std::string& goal,
                                           const std::string& initial_state,
                                           const JudgePictures& pictures) {
  IFL_ASSIGN_OR_RETURN(
      std::string prompt,
      RenderPrompt("roles/goal_judge_vlm", {{"goal", goal}, {"initial_state", initial_state}}));
  std::vector<llm::Message> messages{llm::Message::User(
      std::move(prompt),
      {pictures.before_front, pictures.before_top, pictures.after_front, pictures.after_top})};
  return AskParsed<JudgeVerdict>(context, "judge", "vlm verdict", std::move(messages),
                                 ReplyParser<JudgeVerdict>(ParseJudgeVerdict));
}

}  // namespace ifl::agents
