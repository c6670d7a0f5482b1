#include "scripted_provider.h"

#include <fmt/core.h>

#include <sstream>

#include "core/json.h"

namespace ifl::testing {

Result<ScriptedProvider> ScriptedProvider::Load(const std::filesystem::path& path) {
  IFL_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  ScriptedProvider p;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = fmt::format("{}:{}", path.string(), n);
    IFL_ASSIGN_OR_RETURN(Json j, ParseJson(line, where));
    if (!j.contains("role"))
      return MakeError(ErrorCode::kParse, "fixture line without role", where);
    std::string reply;
    if (j.contains("reply")) {
      reply = j["reply"].get<std::string>();
    } else if (j.contains("reply_lines")) {
      for (const auto& l : j["reply_lines"]) reply += l.get<std::string>() + "\n";
    } else {
      return MakeError(ErrorCode::kParse, "fixture line without reply/reply_lines", where);
    }
    p.Add(j["role"].get<std::string>(), std::move(reply));
  }
  return p;
}

Result<llm::ChatResponse> ScriptedProvider::Chat(const std::vector<llm::Message>& messages,
                                                 const llm::ChatOptions& options) {
  std::lock_guard lock(mutex_);
  calls_.push_back({options.role, messages});
  auto& served = served_[options.role];
  auto it = replies_.find(options.role);
  if (it == replies_.end() || served >= it->second.size()) {
    return MakeError(ErrorCode::kNotFound,
                     fmt::format("fixture has no reply left for role \"{}\"", options.role));
  }
  llm::ChatResponse r;
  r.text = it->second[served++];
  r.model = "fixture";
  r.finish_reason = "stop";
  r.usage = {100, 50, 150, true};
  return r;
}

std::size_t ScriptedProvider::Remaining(const std::string& role) const {
  auto it = replies_.find(role);
  if (it == replies_.end()) return 0;
  auto s = served_.find(role);
  return it->second.size() - (s == served_.end() ? 0 : s->second);
}

std::filesystem::path FixturePath(const std::string& name) {
  return std::filesystem::path("tests/data/fixtures") / name;
}

}  // namespace ifl::testing
