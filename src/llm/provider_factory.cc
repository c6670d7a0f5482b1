#include "llm/provider_factory.h"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>

#include "llm/limited_provider.h"
#include "llm/record_provider.h"
#include "llm/replay_provider.h"
#include "llm/response_cache.h"

namespace ifl::llm {
namespace {

constexpr std::string_view kForms =
    "expected openai:MODEL[@BASE_URL], replay:FILE, record:FILE=SPEC, exchange:DIR or "
    "command:CMD";

Result<std::shared_ptr<Provider>> MakeBase(const ProviderSpec& spec, const ProviderOptions& options,
                                           bool& cacheable) {
  cacheable = true;
  if (spec.kind == "openai") {
    IFL_ASSIGN_OR_RETURN(auto p, OpenAiProvider::Create(spec.model, spec.base_url, options.openai));
    return std::shared_ptr<Provider>(std::move(p));
  }
  if (spec.kind == "exchange") {
    ExchangeOptions exchange = options.exchange;
    if (!exchange.on_wait) {
      exchange.on_wait = [](const std::string& line) {
        std::fprintf(stderr, "instructflow: %s\n", line.c_str());
      };
    }
    IFL_ASSIGN_OR_RETURN(auto p, ExchangeProvider::Open(spec.argument, std::move(exchange)));
    return std::shared_ptr<Provider>(std::move(p));
  }
  if (spec.kind == "command") {
    return std::shared_ptr<Provider>(
        std::make_shared<CommandProvider>(spec.argument, options.command));
  }
  cacheable = false;
  IFL_ASSIGN_OR_RETURN(auto p, ReplayProvider::Open(spec.argument, options.replay_strict));
  return std::shared_ptr<Provider>(std::move(p));
}

Result<std::shared_ptr<Provider>> MakeChain(std::string_view text, const ProviderOptions& options,
                                            const std::shared_ptr<ResponseCache>& shared_cache) {
  IFL_ASSIGN_OR_RETURN(auto spec, ParseProviderSpec(text));
  if (spec.kind == "record") {
    IFL_ASSIGN_OR_RETURN(auto inner, MakeChain(spec.inner, options, shared_cache));
    return std::shared_ptr<Provider>(std::make_shared<RecordProvider>(inner, spec.argument));
  }
  bool cacheable = false;
  IFL_ASSIGN_OR_RETURN(auto provider, MakeBase(spec, options, cacheable));
  if (options.max_concurrency > 0 && spec.kind != "replay") {
    provider = std::make_shared<LimitedProvider>(provider, options.max_concurrency);
  }
  if (cacheable && shared_cache)
    provider = std::make_shared<CachingProvider>(provider, shared_cache);
  return provider;
}

}  // namespace

Result<ProviderSpec> ParseProviderSpec(std::string_view text) {
  const auto bad = [&](std::string why) {
    return MakeError(ErrorCode::kInvalidArgument, fmt::format("bad LLM spec '{}': {}", text, why));
  };
  const auto colon = text.find(':');
  if (colon == std::string_view::npos) return bad(std::string(kForms));
  ProviderSpec spec;
  spec.kind = std::string(text.substr(0, colon));
  const std::string rest(text.substr(colon + 1));
  if (spec.kind == "openai") {
    const auto at = rest.find('@');
    spec.model = rest.substr(0, at);
    spec.base_url =
        at == std::string::npos ? std::string(kDefaultOpenAiBaseUrl) : rest.substr(at + 1);
    if (spec.model.empty()) return bad("the model name is empty (e.g. openai:gpt-4o)");
    if (spec.base_url.empty()) return bad("the base URL after '@' is empty");
    return spec;
  }
  if (spec.kind == "record") {
    const auto eq = rest.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == rest.size()) {
      return bad(
          "record needs a file and the spec it wraps: record:FILE=SPEC "
          "(e.g. record:run.jsonl=openai:gpt-4o)");
    }
    spec.argument = rest.substr(0, eq);
    spec.inner = rest.substr(eq + 1);
    return spec;
  }
  if (spec.kind == "replay" || spec.kind == "exchange" || spec.kind == "command") {
    if (rest.empty()) {
      return bad(fmt::format("{} needs {}", spec.kind,
                             spec.kind == "replay"     ? "a transcript file"
                             : spec.kind == "exchange" ? "a directory"
                                                       : "a command line"));
    }
    spec.argument = rest;
    return spec;
  }
  return bad(fmt::format("unknown provider '{}'; {}", spec.kind, kForms));
}

Result<std::shared_ptr<Provider>> MakeProvider(std::string_view spec,
                                               const ProviderOptions& options) {
  std::shared_ptr<ResponseCache> cache;
  if (options.cache) {
    // Only open the cache file when some layer of the chain can use it.
    IFL_ASSIGN_OR_RETURN(auto parsed, ParseProviderSpec(spec));
    while (parsed.kind == "record") {
      IFL_ASSIGN_OR_RETURN(parsed, ParseProviderSpec(parsed.inner));
    }
    if (parsed.kind != "replay") {
      IFL_ASSIGN_OR_RETURN(cache,
                           ResponseCache::Open(options.cache_path.empty() ? DefaultCachePath()
                                                                          : options.cache_path));
    }
  }
  IFL_ASSIGN_OR_RETURN(auto provider, MakeChain(spec, options, cache));
  return std::shared_ptr<Provider>(
      std::make_shared<AccountedProvider>(provider, options.accounting));
}

Result<std::string> ResolveSpec(std::string_view cli_value, std::string_view config_value) {
  if (!cli_value.empty()) return std::string(cli_value);
  if (const char* env = std::getenv("INSTRUCTFLOW_LLM"); env && *env) return std::string(env);
  if (!config_value.empty()) return std::string(config_value);
  return MakeError(ErrorCode::kInvalidArgument,
                   "no model given: pass --llm SPEC, set INSTRUCTFLOW_LLM, or set the config "
                   "file's llm entry (" +
                       std::string(kForms) + ")");
}

}  // namespace ifl::llm
