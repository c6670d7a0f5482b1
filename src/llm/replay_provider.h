// ReplayProvider (`replay:FILE`): answers from a transcript. Strict by default: a request
// must match a recorded one exactly (model, messages, options); a miss is an error naming
// the closest recorded line and the first message that differs. Lenient mode matches on
// the messages alone. A request recorded N times is answered with its N answers in order,
// then the last one again.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "llm/provider.h"
#include "llm/transcript.h"

namespace ifl::llm {

class ReplayProvider final : public Provider {
 public:
  static Result<std::unique_ptr<ReplayProvider>> Open(const std::filesystem::path& path,
                                                      bool strict = true);

  Result<ChatResponse> Chat(const std::vector<Message>& messages,
                            const ChatOptions& options) override;
  std::string Model() const override { return model_; }
  std::string Describe() const override { return "replay:" + path_.string(); }

  std::size_t size() const { return entries_.size(); }

 private:
  ReplayProvider(std::filesystem::path path, std::vector<TranscriptEntry> entries, bool strict);
  std::string MatchKey(const Json& request) const;
  std::string DescribeMiss(const Json& request) const;

  std::filesystem::path path_;
  std::vector<TranscriptEntry> entries_;
  bool strict_;
  std::string model_;
  std::map<std::string, std::vector<std::size_t>> by_key_;  // key -> entry indices in order
  std::mutex mutex_;
  std::map<std::string, std::size_t> served_;  // key -> answers served so far
};

}  // namespace ifl::llm
