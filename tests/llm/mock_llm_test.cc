// OpenAiProvider against a real third-party OpenAI-compatible server, @dwmkerr/mock-llm
// (installed by install_mock_llm.sh into $IFL_BUILD_DIR/npm), started here on a free
// 127.0.0.1 port and stopped at the end. Skips only where npm/node are absent.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "llm/openai_provider.h"
#include "test_util.h"

extern char** environ;

namespace ifl::llm {
namespace {

using ::testing::HasSubstr;

bool OnPath(const std::string& program) {
  return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

int FreeLoopbackPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  ::close(fd);
  return ntohs(addr.sin_port);
}

constexpr const char* kConfig = R"yaml(rules:
  - path: "/v1/chat/completions"
    method: "POST"
    match: "@"
    response:
      status: 200
      content: |
        {
          "id": "chatcmpl-{{timestamp}}",
          "object": "chat.completion",
          "model": "{{jmes request body.model}}",
          "choices": [{
            "message": {"role": "assistant", "content": "{{jmes request body.messages[-1].content}}"},
            "finish_reason": "stop"
          }]
        }
  - path: "/v1/chat/completions"
    match: "contains(body.messages[-1].content, 'error-401')"
    response:
      status: 401
      content: |
        {"error": {"message": "Incorrect API key provided.", "type": "invalid_request_error",
                   "param": null, "code": "invalid_api_key"}}
)yaml";

class MockLlmTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!OnPath("npm") || !OnPath("node")) {
      GTEST_SKIP() << "npm/node not found: the @dwmkerr/mock-llm test needs them "
                      "(apt-get install npm)";
    }
    const char* build = std::getenv("IFL_BUILD_DIR");
    const std::filesystem::path main = std::filesystem::path(build ? build : "build") / "npm" /
                                       "node_modules/@dwmkerr/mock-llm/dist/main.js";
    ASSERT_TRUE(std::filesystem::exists(main))
        << main << " is missing: run tests/llm/install_mock_llm.sh " << (build ? build : "build")
        << "/npm (the CTest fixture llm.install_mock_llm does)";
    dir_ = testing::FreshDir("mockllm");
    std::ofstream(dir_ / "mock-llm.yaml") << kConfig;
    port_ = FreeLoopbackPort();
    const std::string host = "HOST=127.0.0.1", port = "PORT=" + std::to_string(port_);
    std::vector<char*> env;
    for (char** e = environ; *e; ++e) env.push_back(*e);
    env.push_back(const_cast<char*>(host.c_str()));
    env.push_back(const_cast<char*>(port.c_str()));
    env.push_back(nullptr);
    const std::string config = (dir_ / "mock-llm.yaml").string(), script = main.string();
    const std::string log = (dir_ / "server.log").string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    const char* argv[] = {"node", script.c_str(), "--config", config.c_str(), nullptr};
    ASSERT_EQ(posix_spawnp(&pid_, "node", &actions, nullptr, const_cast<char**>(argv), env.data()),
              0);
    posix_spawn_file_actions_destroy(&actions);
    // Ready when the health endpoint answers (node start-up can take seconds here).
    const std::string health = "curl -s -o /dev/null --noproxy '*' --max-time 1 http://127.0.0.1:" +
                               std::to_string(port_) + "/health";
    for (int i = 0; i < 300; ++i) {
      if (std::system(health.c_str()) == 0) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    FAIL() << "mock-llm did not start; its log: " << *ReadFile(log);
  }
  void TearDown() override {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  std::unique_ptr<OpenAiProvider> Client() {
    OpenAiOptions options;
    options.api_key_env = "IFL_MOCK_LLM_KEY";
    options.retry.max_retries = 0;
    auto client = OpenAiProvider::Create(
        "gpt-4", "http://127.0.0.1:" + std::to_string(port_) + "/v1", options);
    EXPECT_TRUE(client.has_value());
    return std::move(*client);
  }

  std::filesystem::path dir_;
  int port_ = 0;
  pid_t pid_ = -1;
};

TEST_F(MockLlmTest, EchoesTheLastMessageWithoutUsage) {
  auto response = Client()->Chat(
      {Message::System("You are a planner."), Message::User("Stack the red block on the blue one")},
      {});
  ASSERT_TRUE(response.has_value()) << response.error().ToString();
  EXPECT_EQ(response->text, "Stack the red block on the blue one");
  EXPECT_EQ(response->model, "gpt-4");
  EXPECT_EQ(response->finish_reason, "stop");
  EXPECT_FALSE(response->usage.reported);  // mock-llm sends no usage: nothing invented
}

TEST_F(MockLlmTest, Its401IsAnImmediateCredentialError) {
  auto response = Client()->Chat({Message::User("please error-401")}, {});
  ASSERT_FALSE(response.has_value());
  EXPECT_EQ(response.error().code, ErrorCode::kRejected);
  EXPECT_THAT(response.error().message, HasSubstr("HTTP 401"));
  EXPECT_THAT(response.error().message, HasSubstr("Incorrect API key provided."));
}

}  // namespace
}  // namespace ifl::llm
