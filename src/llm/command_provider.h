// CommandProvider (`command:CMD`): runs CMD through /bin/sh for every call, writes the
// request JSON (RequestToJson plus "role"/"episode") to its stdin and takes its stdout,
// verbatim, as the answer. A non-zero exit or a timeout is an error showing stderr's tail.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "llm/provider.h"

namespace ifl::llm {

struct CommandOptions {
  std::chrono::milliseconds timeout{std::chrono::minutes(10)};
  std::string model = "command";
};

class CommandProvider final : public Provider {
 public:
  explicit CommandProvider(std::string command, CommandOptions options = {})
      : command_(std::move(command)), options_(std::move(options)) {}

  Result<ChatResponse> Chat(const std::vector<Message>& messages,
                            const ChatOptions& options) override;
  std::string Model() const override { return options_.model; }
  std::string Describe() const override { return "command:" + command_; }

 private:
  std::string command_;
  CommandOptions options_;
};

}  // namespace ifl::llm
