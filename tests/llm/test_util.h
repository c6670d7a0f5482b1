// Test helpers for the llm tests: a fresh temporary directory per test and a scripted
// in-memory provider that counts its calls.
#pragma once

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <string>

#include "llm/provider.h"

namespace ifl::llm::testing {

inline std::filesystem::path FreshDir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("ifl_llm_" + name + "_" + info->test_suite_name() + "_" + info->name() + "_" +
              std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Answers "<model> says: <last message>#<call number>" so that every call differs.
class CountingProvider final : public Provider {
 public:
  explicit CountingProvider(std::string model = "counting") : model_(std::move(model)) {}
  Result<ChatResponse> Chat(const std::vector<Message>& messages, const ChatOptions&) override {
    const int n = ++calls_;
    ChatResponse r;
    r.text = model_ + " says: " + messages.back().text + "#" + std::to_string(n);
    r.model = model_;
    r.finish_reason = "stop";
    r.usage = {5, 3, 8, true};
    r.latency_ms = 2.0;
    return r;
  }
  std::string Model() const override { return model_; }
  std::string Describe() const override { return "counting:" + model_; }
  int calls() const { return calls_.load(); }

 private:
  std::string model_;
  std::atomic<int> calls_{0};
};

}  // namespace ifl::llm::testing
