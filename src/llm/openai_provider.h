// OpenAiProvider: an OpenAI-compatible /chat/completions client over libcurl (OpenAI, vLLM,
// the llama.cpp server, Ollama). HTTPS anywhere, plain HTTP to loopback only. Retries 429,
// 5xx and network errors with exponential backoff honouring Retry-After; fails at once, with
// the cause named, on 400/401/403/404.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "llm/provider.h"

namespace ifl::llm {

struct RetryPolicy {
  int max_retries = 4;  // attempts after the first
  std::chrono::milliseconds initial_backoff{1000};
  double multiplier = 2.0;
  std::chrono::milliseconds max_backoff{30000};
  // A server's Retry-After is honoured up to this long.
  std::chrono::milliseconds max_retry_after{120000};
};

struct OpenAiOptions {
  // The environment variable holding the API key. A loopback server needs none; any other
  // host fails at construction when the variable is unset.
  std::string api_key_env = "OPENAI_API_KEY";
  std::chrono::milliseconds connect_timeout{10000};
  std::chrono::milliseconds request_timeout{300000};  // one attempt, body included
  RetryPolicy retry;
  // How to wait between attempts; tests replace it to observe the delays without waiting.
  std::function<void(std::chrono::milliseconds)> sleep;
};

class OpenAiProvider final : public Provider {
 public:
  // `base_url` is the API root ("https://api.openai.com/v1", "http://localhost:11434/v1");
  // a URL with no path gets "/v1" appended.
  static Result<std::unique_ptr<OpenAiProvider>> Create(std::string model, std::string base_url,
                                                        OpenAiOptions options = {});

  Result<ChatResponse> Chat(const std::vector<Message>& messages,
                            const ChatOptions& options) override;
  std::string Model() const override { return model_; }
  std::string Describe() const override { return "openai:" + model_ + "@" + base_url_; }

  // The /chat/completions body this provider sends (exposed for tests and debugging).
  Json RequestBody(const std::vector<Message>& messages, const ChatOptions& options) const;

 private:
  OpenAiProvider(std::string model, std::string base_url, std::string api_key, bool loopback,
                 OpenAiOptions options);

  std::string model_;
  std::string base_url_;
  std::string api_key_;
  bool loopback_ = false;
  OpenAiOptions options_;
};

// Parses a /chat/completions reply body, tolerating the differences between servers
// (missing usage or model, null content, content as a list of parts, null finish_reason).
Result<ChatResponse> ParseChatCompletion(std::string_view body, std::string_view requested_model);

}  // namespace ifl::llm
