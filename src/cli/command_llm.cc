// `instructflow llm ping --llm SPEC`: sends one message through the LLM layer and prints
// the answer, the model, the finish reason, token usage and latency. Checks that a server,
// key, transcript or exchange directory works before a long run.
#include <fmt/core.h>

#include <string>

#include "cli/commands.h"
#include "llm/provider_factory.h"

namespace ifl::cli {
namespace {

struct LlmArgs {
  std::string spec;
  std::string message = "Reply with the single word: pong";
  std::string cache_path;
  bool no_cache = false;
  double temperature = 0.0;
};

LlmArgs& ParsedLlmArgs() {
  static LlmArgs args;
  return args;
}

int RunPing() {
  const LlmArgs& args = ParsedLlmArgs();
  auto spec = llm::ResolveSpec(args.spec, "");
  if (!spec) return Fail(spec.error().ToString());
  llm::ProviderOptions options;
  options.cache = !args.no_cache;
  options.cache_path = args.cache_path;
  options.accounting = std::make_shared<llm::Accounting>();
  auto provider = llm::MakeProvider(*spec, options);
  if (!provider) return Fail(provider.error().ToString());
  llm::ChatOptions chat;
  chat.temperature = args.temperature;
  chat.role = "ping";
  auto response = (*provider)->Chat({llm::Message::User(args.message)}, chat);
  if (!response) return Fail(response.error().ToString());
  fmt::print("{}\n", response->text);
  fmt::print(stderr, "model: {}  finish: {}  latency: {:.1f} ms  attempts: {}{}\n", response->model,
             response->finish_reason, response->latency_ms, response->attempts,
             response->cached ? "  (cached)" : "");
  if (response->usage.reported) {
    fmt::print(stderr, "tokens: {} prompt + {} completion = {}\n", response->usage.prompt_tokens,
               response->usage.completion_tokens, response->usage.total_tokens);
  } else {
    fmt::print(stderr, "tokens: not reported by the server\n");
  }
  return 0;
}

}  // namespace

Command LlmCommand() {
  return {"llm",
          [](CLI::App& app) {
            auto* llm = app.add_subcommand("llm", "Talk to the configured model");
            llm->require_subcommand(1);
            auto* ping = llm->add_subcommand("ping", "Send one message and print the answer");
            LlmArgs& args = ParsedLlmArgs();
            ping->add_option("--llm", args.spec,
                             "openai:MODEL[@URL] | replay:FILE | record:FILE=SPEC | "
                             "exchange:DIR | command:CMD (default: $INSTRUCTFLOW_LLM)");
            ping->add_option("-m,--message", args.message, "The message to send");
            ping->add_option("--temperature", args.temperature, "Sampling temperature");
            ping->add_flag("--no-cache", args.no_cache, "Bypass the persistent answer cache");
            ping->add_option("--cache", args.cache_path, "Cache file (default: ~/.cache/...)");
          },
          [] { return RunPing(); }};
}

}  // namespace ifl::cli
