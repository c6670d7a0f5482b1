#include "fake_openai_server.h"

#include <httplib.h>

#include "core/check.h"

namespace ifl::llm::testing {

std::string FakeOpenAiServer::CompletionBody(const std::string& text, bool with_usage,
                                             const std::string& model) {
  Json body = {{"id", "chatcmpl-test"},
               {"object", "chat.completion"},
               {"model", model},
               {"choices",
                {{{"index", 0},
                  {"message", {{"role", "assistant"}, {"content", text}}},
                  {"finish_reason", "stop"}}}}};
  if (with_usage) {
    body["usage"] = {{"prompt_tokens", 11}, {"completion_tokens", 7}, {"total_tokens", 18}};
  }
  return body.dump();
}

FakeOpenAiServer::FakeOpenAiServer() : server_(std::make_unique<httplib::Server>()) {
  // Without TCP_NODELAY every request waits ~40 ms on Nagle + delayed ACK (stack-notes §6).
  server_->set_tcp_nodelay(true);
  server_->Post(
      "/v1/chat/completions", [this](const httplib::Request& req, httplib::Response& res) {
        Reply reply;
        bool scripted = false;
        {
          std::lock_guard lock(mutex_);
          received_.push_back(
              {Json::parse(req.body, nullptr, false), req.get_header_value("Authorization")});
          if (!script_.empty()) {
            reply = script_.front();
            script_.pop_front();
            scripted = true;
          }
        }
        if (!scripted) {
          const Json body = Json::parse(req.body, nullptr, false);
          std::string last;
          if (body.is_object() && body.contains("messages") && !body["messages"].empty()) {
            const Json& content = body["messages"].back()["content"];
            last = content.is_string() ? content.get<std::string>() : content.dump();
          }
          reply.body = CompletionBody("echo: " + last);
        }
        if (reply.delay.count() > 0) std::this_thread::sleep_for(reply.delay);
        res.status = reply.status;
        for (const auto& [k, v] : reply.headers) res.set_header(k, v);
        res.set_content(reply.body, "application/json");
      });
  port_ = server_->bind_to_any_port("127.0.0.1");
  IFL_CHECK(port_ > 0, "cannot bind the fake server to 127.0.0.1");
  // The socket already listens after bind: connections queue until the loop runs.
  thread_ = std::thread([this] { server_->listen_after_bind(); });
  // stop() is a no-op before the loop runs, so the destructor must not race its start.
  while (!server_->is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

FakeOpenAiServer::~FakeOpenAiServer() {
  server_->stop();
  thread_.join();
}

void FakeOpenAiServer::Push(Reply reply) {
  std::lock_guard lock(mutex_);
  script_.push_back(std::move(reply));
}

std::string FakeOpenAiServer::base_url() const {
  return "http://127.0.0.1:" + std::to_string(port_) + "/v1";
}

std::vector<FakeOpenAiServer::Received> FakeOpenAiServer::received() const {
  std::lock_guard lock(mutex_);
  return received_;
}

}  // namespace ifl::llm::testing
