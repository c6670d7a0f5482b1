// MakeProvider(spec, options): builds the provider chain one spec string names.
//   openai:MODEL[@BASE_URL]   OpenAI-compatible server (default https://api.openai.com/v1)
//   replay:FILE               answers from a transcript (strict unless options say otherwise)
//   record:FILE=SPEC          SPEC's provider, appending every answer to FILE
//   exchange:DIR              a human or agent answers through files (docs/llm-exchange.md)
//   command:CMD               CMD reads the request JSON on stdin, prints the answer
// The chain is  base -> LimitedProvider -> CachingProvider -> RecordProvider ->
// AccountedProvider, each layer present only when asked for; replay is never cached.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "llm/accounting.h"
#include "llm/command_provider.h"
#include "llm/exchange_provider.h"
#include "llm/openai_provider.h"
#include "llm/provider.h"

namespace ifl::llm {

struct ProviderOptions {
  OpenAiOptions openai;
  ExchangeOptions exchange;
  CommandOptions command;
  bool replay_strict = true;
  // The persistent cache of temperature-0 answers (`--no-cache` sets this false).
  bool cache = true;
  std::filesystem::path cache_path;  // empty: DefaultCachePath()
  // At most this many calls in flight to the base provider; 0 means no limit.
  int max_concurrency = 0;
  // Receives every call's accounting (may be null).
  std::shared_ptr<Accounting> accounting;
};

// A spec split into its kind ("openai", "replay", ...) and the rest.
struct ProviderSpec {
  std::string kind;
  std::string model;     // openai
  std::string base_url;  // openai
  std::string argument;  // replay/record file, exchange dir, command line
  std::string inner;     // record: the wrapped spec
};

Result<ProviderSpec> ParseProviderSpec(std::string_view spec);

Result<std::shared_ptr<Provider>> MakeProvider(std::string_view spec,
                                               const ProviderOptions& options = {});

// The spec to use: the command-line value when given, else $INSTRUCTFLOW_LLM, else the
// config file's value; an error naming all three when none is set.
Result<std::string> ResolveSpec(std::string_view cli_value, std::string_view config_value);

inline constexpr std::string_view kDefaultOpenAiBaseUrl = "https://api.openai.com/v1";

}  // namespace ifl::llm
