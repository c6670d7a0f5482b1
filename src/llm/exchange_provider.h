// ExchangeProvider (`exchange:DIR`): a human or an external agent plays the model through
// files. Each call writes NNNN.request.json and a readable NNNN.prompt.md, then waits for
// NNNN.response.md (or NNNN.error.md) up to a timeout. Protocol: docs/llm-exchange.md.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>

#include "llm/provider.h"

namespace ifl::llm {

struct ExchangeOptions {
  std::chrono::milliseconds timeout{std::chrono::hours(1)};
  std::chrono::milliseconds poll_interval{200};
  std::string model = "exchange";  // the name recorded for its answers
  // Told once per request, before the wait starts, where the answer is expected ("waiting for
  // DIR/0003.response.md (prompt: DIR/0003.prompt.md)"); MakeProvider prints it on stderr.
  std::function<void(const std::string&)> on_wait;
};

class ExchangeProvider final : public Provider {
 public:
  // Creates DIR if needed. Numbering continues after the highest NNNN already there, so a
  // second session never overwrites the first one's files; each request claims its number
  // by creating NNNN.prompt.md exclusively, so providers sharing DIR (the judge and the
  // planner of one run, parallel `bench` jobs) never answer each other's requests.
  static Result<std::unique_ptr<ExchangeProvider>> Open(const std::filesystem::path& dir,
                                                        ExchangeOptions options = {});

  Result<ChatResponse> Chat(const std::vector<Message>& messages,
                            const ChatOptions& options) override;
  std::string Model() const override { return options_.model; }
  std::string Describe() const override { return "exchange:" + dir_.string(); }

  // File stem of request number n ("0007").
  static std::string Stem(int n);

 private:
  ExchangeProvider(std::filesystem::path dir, ExchangeOptions options, int next)
      : dir_(std::move(dir)), options_(std::move(options)), next_(next) {}

  // The next free request number, claimed in the directory (so several providers and
  // processes on one directory never share a number).
  Result<int> ClaimNumber();

  std::filesystem::path dir_;
  ExchangeOptions options_;
  std::mutex mutex_;
  int next_;
};

// The file an attached image of a request is decoded into, beside the request:
// "NNNN.message-<i>.image-<k>.png" (message i of the request, its k-th image).
std::string ExchangeImageFileName(int number, std::size_t message, std::size_t image,
                                  std::string_view mime_type);

// The readable prompt file written for a request.
std::string RenderPromptMarkdown(int number, const std::vector<Message>& messages,
                                 const ChatOptions& options, std::string_view response_file);

}  // namespace ifl::llm
