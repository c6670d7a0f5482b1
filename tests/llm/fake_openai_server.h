// FakeOpenAiServer: an OpenAI-compatible /v1/chat/completions server on 127.0.0.1 (a free
// port), run inside a test with cpp-httplib. Replies are scripted in order; once the script
// is used up it answers "echo: <last user message>" with usage. Every request is kept.
#pragma once

#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/json.h"

namespace httplib {
class Server;
}

namespace ifl::llm::testing {

class FakeOpenAiServer {
 public:
  struct Reply {
    int status = 200;
    std::string body;
    std::map<std::string, std::string> headers;
    std::chrono::milliseconds delay{0};  // sleep before answering
  };
  struct Received {
    Json body;
    std::string authorization;
  };

  FakeOpenAiServer();
  ~FakeOpenAiServer();

  void Push(Reply reply);
  void Push(int status, std::string body, std::map<std::string, std::string> headers = {},
            std::chrono::milliseconds delay = std::chrono::milliseconds(0)) {
    Push(Reply{status, std::move(body), std::move(headers), delay});
  }
  std::string base_url() const;  // "http://127.0.0.1:PORT/v1"
  std::vector<Received> received() const;
  int port() const { return port_; }

  // A well-formed completion; `with_usage` false leaves "usage" out (as mock-llm does).
  static std::string CompletionBody(const std::string& text, bool with_usage = true,
                                    const std::string& model = "fake-model");

 private:
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  int port_ = 0;
  mutable std::mutex mutex_;
  std::deque<Reply> script_;
  std::vector<Received> received_;
};

}  // namespace ifl::llm::testing
