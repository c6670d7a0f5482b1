// A test provider that serves hand-written fixture replies (tests/data/fixtures/*.fixture.jsonl)
// in order per agent role (ChatOptions::role) and records every request. Fixture lines:
//   {"role": "planner", "reply": "..."}   or   {"role": "codegen", "reply_lines": ["...", ...]}
// The replies are written by hand for the tests; they are not model output.
#pragma once

#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "core/error.h"
#include "llm/provider.h"

namespace ifl::testing {

struct ScriptedCall {
  std::string role;
  std::vector<llm::Message> messages;
};

class ScriptedProvider final : public llm::Provider {
 public:
  static Result<ScriptedProvider> Load(const std::filesystem::path& path);
  void Add(std::string role, std::string reply) { replies_[role].push_back(std::move(reply)); }

  Result<llm::ChatResponse> Chat(const std::vector<llm::Message>& messages,
                                 const llm::ChatOptions& options) override;
  std::string Model() const override { return "fixture"; }
  std::string Describe() const override { return "fixture:scripted"; }

  const std::vector<ScriptedCall>& calls() const { return calls_; }
  std::size_t Remaining(const std::string& role) const;

  ScriptedProvider() = default;
  ScriptedProvider(ScriptedProvider&& other) noexcept
      : replies_(std::move(other.replies_)),
        served_(std::move(other.served_)),
        calls_(std::move(other.calls_)) {}

 private:
  std::map<std::string, std::vector<std::string>> replies_;
  std::map<std::string, std::size_t> served_;
  std::vector<ScriptedCall> calls_;
  std::mutex mutex_;
};

// tests/data/fixtures/<name> (tests run from the source root).
std::filesystem::path FixturePath(const std::string& name);

}  // namespace ifl::testing
