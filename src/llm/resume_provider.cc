#include "llm/resume_provider.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <fmt/core.h>

namespace ifl::llm {

Result<ChatResponse> ResumeProvider::Chat(const std::vector<Message>& messages,
                                          const ChatOptions& options) {
  {
    std::lock_guard lock(mutex_);
    if (!live_mode_ && replayed_ < static_cast<int>(replay_->size())) {
      auto answer = replay_->Chat(messages, options);
      if (answer) {
        ++replayed_;
        return answer;
      }
    }
    live_mode_ = true;
  }
  return live_->Chat(messages, options);
}

int ResumeProvider::replayed() const {
  std::lock_guard lock(mutex_);
  return replayed_;
}

bool ResumeProvider::live() const {
  std::lock_guard lock(mutex_);
  return live_mode_;
}

Result<std::size_t> TrimPartialLastLine(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return MakeError(ErrorCode::kNotFound, "cannot read the transcript", path.string());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  if (text.empty() || text.back() == '\n') return std::size_t{0};
  const std::size_t keep = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  std::error_code ec;
  std::filesystem::resize_file(path, keep, ec);
  if (ec) {
    return MakeError(ErrorCode::kIo, "cannot cut the partial last line: " + ec.message(),
                     path.string());
  }
  return text.size() - keep;
}

Result<std::unique_ptr<ResumeProvider>> OpenResumed(const std::filesystem::path& transcript,
                                                    const std::string& spec,
                                                    const ProviderOptions& options,
                                                    std::size_t* dropped) {
  IFL_ASSIGN_OR_RETURN(const std::size_t cut, TrimPartialLastLine(transcript));
  if (dropped != nullptr) *dropped = cut;
  IFL_ASSIGN_OR_RETURN(auto replay, ReplayProvider::Open(transcript.string()));
  IFL_ASSIGN_OR_RETURN(auto live,
                       MakeProvider(fmt::format("record:{}={}", transcript.string(), spec), options));
  return std::make_unique<ResumeProvider>(std::move(replay), std::move(live));
}

}  // namespace ifl::llm
