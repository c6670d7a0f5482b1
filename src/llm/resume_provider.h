// ResumeProvider: continues an interrupted episode. It answers from the transcript the run
// kept (the answers already paid for) while the requests are the recorded ones, then from the
// live provider for good: the first request the transcript does not hold (or one past its
// last entry) is where the interrupted run stopped. Each transcript entry is used once.
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>

#include "llm/provider.h"
#include "llm/provider_factory.h"
#include "llm/replay_provider.h"

namespace ifl::llm {

class ResumeProvider final : public Provider {
 public:
  ResumeProvider(std::unique_ptr<ReplayProvider> replay, std::shared_ptr<Provider> live)
      : replay_(std::move(replay)), live_(std::move(live)) {}

  Result<ChatResponse> Chat(const std::vector<Message>& messages,
                            const ChatOptions& options) override;
  std::string Model() const override { return live_->Model(); }
  std::string Describe() const override { return live_->Describe(); }

  // Answers the transcript holds; answers served from it so far; whether the live provider took
  // over.
  std::size_t kept() const { return replay_->size(); }
  int replayed() const;
  bool live() const;

 private:
  std::unique_ptr<ReplayProvider> replay_;
  std::shared_ptr<Provider> live_;
  mutable std::mutex mutex_;
  int replayed_ = 0;
  bool live_mode_ = false;
};

// Makes the transcript at `path` safe to append to after a SIGKILL: a last line without its
// newline (the write in flight) is cut off. Returns how many bytes were dropped.
Result<std::size_t> TrimPartialLastLine(const std::filesystem::path& path);

// Continues the episode whose answers `transcript` holds: its partial last line (if any) is cut
// off, its answers are replayed, and the live model `spec` answers the rest, its answers appended
// to the same transcript. `dropped`, if given, receives the bytes cut off.
Result<std::unique_ptr<ResumeProvider>> OpenResumed(const std::filesystem::path& transcript,
                                                    const std::string& spec,
                                                    const ProviderOptions& options,
                                                    std::size_t* dropped = nullptr);

}  // namespace ifl::llm
