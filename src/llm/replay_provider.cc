#include "llm/replay_provider.h"

#include <fmt/format.h>

#include <algorithm>

namespace ifl::llm {
namespace {

std::string Excerpt(const std::string& text, std::size_t at) {
  const std::size_t begin = at > 30 ? at - 30 : 0;
  std::string s = text.substr(begin, 60);
  for (char& c : s) {
    if (c == '\n') c = ' ';
  }
  return (begin > 0 ? "..." : "") + s + (begin + 60 < text.size() ? "..." : "");
}

// How a recorded request differs from the asked one, first difference only.
std::string FirstDifference(const Json& recorded, const Json& asked, bool strict) {
  const Json& rm = recorded["messages"];
  const Json& am = asked["messages"];
  for (std::size_t i = 0; i < std::min(rm.size(), am.size()); ++i) {
    if (rm[i] == am[i]) continue;
    if (rm[i]["role"] != am[i]["role"]) {
      return fmt::format("message {} has role {} here but {} in the transcript", i,
                         am[i]["role"].get<std::string>(), rm[i]["role"].get<std::string>());
    }
    const std::string r = rm[i]["content"], a = am[i]["content"];
    if (r != a) {
      std::size_t at = 0;
      while (at < r.size() && at < a.size() && r[at] == a[at]) ++at;
      return fmt::format(
          "message {} ({}) differs at character {}: requested \"{}\", recorded \"{}\"", i,
          am[i]["role"].get<std::string>(), at, Excerpt(a, at), Excerpt(r, at));
    }
    return fmt::format("message {} has different images", i);
  }
  if (rm.size() != am.size()) {
    return fmt::format("the request has {} messages, the recorded one {} (the first {} agree)",
                       am.size(), rm.size(), std::min(rm.size(), am.size()));
  }
  if (strict && recorded["model"] != asked["model"]) {
    return fmt::format("model {} requested, {} recorded", asked["model"].dump(),
                       recorded["model"].dump());
  }
  if (strict && recorded["options"] != asked["options"]) {
    return fmt::format("options {} requested, {} recorded", asked["options"].dump(),
                       recorded["options"].dump());
  }
  return "no difference found";
}

// Leading messages the two requests share; ties favour the same message count.
int Similarity(const Json& recorded, const Json& asked) {
  const Json& rm = recorded["messages"];
  const Json& am = asked["messages"];
  int same = 0;
  while (static_cast<std::size_t>(same) < std::min(rm.size(), am.size()) && rm[same] == am[same]) {
    ++same;
  }
  int score = same * 4;
  if (rm.size() == am.size()) score += 2;
  if (recorded["model"] == asked["model"]) score += 1;
  return score;
}

}  // namespace

Result<std::unique_ptr<ReplayProvider>> ReplayProvider::Open(const std::filesystem::path& path,
                                                             bool strict) {
  IFL_ASSIGN_OR_RETURN(auto entries, ReadTranscript(path));
  return std::unique_ptr<ReplayProvider>(new ReplayProvider(path, std::move(entries), strict));
}

ReplayProvider::ReplayProvider(std::filesystem::path path, std::vector<TranscriptEntry> entries,
                               bool strict)
    : path_(std::move(path)), entries_(std::move(entries)), strict_(strict) {
  model_ = entries_.empty() ? "replay" : entries_.front().request["model"].get<std::string>();
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    by_key_[MatchKey(entries_[i].request)].push_back(i);
  }
}

std::string ReplayProvider::MatchKey(const Json& request) const {
  return strict_ ? request.dump() : request["messages"].dump();
}

std::string ReplayProvider::DescribeMiss(const Json& request) const {
  if (entries_.empty()) return fmt::format("{} holds no requests", path_.string());
  std::size_t best = 0;
  int best_score = -1;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const int score = Similarity(entries_[i].request, request);
    if (score > best_score) best_score = score, best = i;
  }
  return fmt::format("closest is {}:{}: {}", path_.string(), entries_[best].line,
                     FirstDifference(entries_[best].request, request, strict_));
}

Result<ChatResponse> ReplayProvider::Chat(const std::vector<Message>& messages,
                                          const ChatOptions& options) {
  // The requested model is the transcript's own: a replay stands in for that model.
  const Json request = RequestToJson(model_, messages, options);
  const std::string key = MatchKey(request);
  auto it = by_key_.find(key);
  if (it == by_key_.end()) {
    return MakeError(ErrorCode::kNotFound,
                     fmt::format("replay miss: this request is not in the transcript ({} of {} "
                                 "recorded requests compared{}); {}",
                                 entries_.size(), entries_.size(), strict_ ? ", strict" : "",
                                 DescribeMiss(request)),
                     path_.string());
  }
  std::size_t index;
  {
    std::lock_guard lock(mutex_);
    std::size_t& served = served_[key];
    index = it->second[std::min(served, it->second.size() - 1)];
    ++served;
  }
  ChatResponse response = entries_[index].response;
  response.cached = true;
  response.attempts = 0;
  return response;
}

}  // namespace ifl::llm
