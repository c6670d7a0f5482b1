#include "llm/record_provider.h"

namespace ifl::llm {

Result<ChatResponse> RecordProvider::Chat(const std::vector<Message>& messages,
                                          const ChatOptions& options) {
  IFL_ASSIGN_OR_RETURN(auto response, inner_->Chat(messages, options));
  TranscriptEntry entry{RequestToJson(inner_->Model(), messages, options), response, options.role,
                        options.episode, 0};
  auto written = writer_.Append(entry);
  if (!written) return std::unexpected(written.error().WithContext("record"));
  return response;
}

}  // namespace ifl::llm
