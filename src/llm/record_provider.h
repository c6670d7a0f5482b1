// RecordProvider (`record:FILE=SPEC`): wraps any provider and appends every successful
// request/answer pair to a transcript that replay: can serve later. Failed calls are not
// recorded (they are returned to the caller as usual).
#pragma once

#include <filesystem>
#include <memory>

#include "llm/provider.h"
#include "llm/transcript.h"

namespace ifl::llm {

class RecordProvider final : public Provider {
 public:
  RecordProvider(std::shared_ptr<Provider> inner, std::filesystem::path path)
      : inner_(std::move(inner)), writer_(std::move(path)) {}

  // A failure to write the transcript is returned as an error (the answer would otherwise
  // be silently missing from the record).
  Result<ChatResponse> Chat(const std::vector<Message>& messages,
                            const ChatOptions& options) override;
  std::string Model() const override { return inner_->Model(); }
  std::string Describe() const override { return inner_->Describe(); }

 private:
  std::shared_ptr<Provider> inner_;
  TranscriptWriter writer_;
};

}  // namespace ifl::llm
