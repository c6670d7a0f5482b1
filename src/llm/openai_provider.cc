#include "llm/openai_provider.h"

#include <curl/curl.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <ctime>
#include <mutex>
#include <optional>
#include <thread>

namespace ifl::llm {
namespace {

void InitCurlOnce() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

std::string Lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

struct ParsedUrl {
  std::string scheme;
  std::string host;
  std::string path;  // from the first '/' after the authority, may be empty
};

std::optional<ParsedUrl> SplitUrl(std::string_view url) {
  const auto sep = url.find("://");
  if (sep == std::string_view::npos) return std::nullopt;
  ParsedUrl parsed{Lower(url.substr(0, sep)), "", ""};
  std::string_view rest = url.substr(sep + 3);
  const auto slash = rest.find('/');
  std::string_view authority = rest.substr(0, slash);
  if (slash != std::string_view::npos) parsed.path = std::string(rest.substr(slash));
  if (auto at = authority.rfind('@'); at != std::string_view::npos) {
    authority = authority.substr(at + 1);
  }
  if (!authority.empty() && authority.front() == '[') {
    parsed.host = std::string(authority.substr(1, authority.find(']') - 1));
  } else {
    parsed.host = std::string(authority.substr(0, authority.find(':')));
  }
  parsed.host = Lower(parsed.host);
  if (parsed.host.empty()) return std::nullopt;
  return parsed;
}

bool IsLoopback(std::string_view host) {
  return host == "localhost" || host == "::1" || host.starts_with("127.");
}

std::string Snippet(std::string_view body, std::size_t limit = 300) {
  std::string s(body.substr(0, limit));
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  if (body.size() > limit) s += "...";
  return s;
}

// The error text servers put in a non-2xx body: OpenAI/llama.cpp {"error": {"message"}},
// Ollama {"error": "..."}, vLLM {"message": "..."}, FastAPI {"detail": ...}.
std::string ServerMessage(std::string_view body) {
  Json json = Json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (json.is_object()) {
    if (auto it = json.find("error"); it != json.end()) {
      if (it->is_string()) return it->get<std::string>();
      if (it->is_object() && it->contains("message") && (*it)["message"].is_string()) {
        return (*it)["message"].get<std::string>();
      }
    }
    if (json.contains("message") && json["message"].is_string()) return json["message"];
    if (json.contains("detail")) {
      return json["detail"].is_string() ? json["detail"].get<std::string>() : json["detail"].dump();
    }
  }
  return body.empty() ? "(empty body)" : Snippet(body);
}

struct HttpReply {
  CURLcode curl = CURLE_OK;
  std::string curl_error;
  long status = 0;
  std::string body;
  std::optional<std::chrono::milliseconds> retry_after;
};

std::size_t WriteBody(char* data, std::size_t size, std::size_t n, void* user) {
  static_cast<std::string*>(user)->append(data, size * n);
  return size * n;
}

std::size_t ReadHeader(char* data, std::size_t size, std::size_t n, void* user) {
  auto* reply = static_cast<HttpReply*>(user);
  std::string_view line(data, size * n);
  const auto colon = line.find(':');
  if (colon != std::string_view::npos && Lower(line.substr(0, colon)) == "retry-after") {
    std::string value(line.substr(colon + 1));
    value.erase(0, value.find_first_not_of(" \t"));
    value.erase(value.find_last_not_of(" \t\r\n") + 1);
    char* end = nullptr;
    const double seconds = std::strtod(value.c_str(), &end);
    if (end != value.c_str() && *end == '\0' && seconds >= 0) {
      reply->retry_after = std::chrono::milliseconds(static_cast<long long>(seconds * 1000));
    } else if (const std::time_t when = curl_getdate(value.c_str(), nullptr); when > 0) {
      const std::time_t now = std::time(nullptr);
      reply->retry_after = std::chrono::milliseconds(
          std::max<long long>(0, static_cast<long long>(when - now) * 1000));
    }
  }
  return size * n;
}

HttpReply Post(const std::string& url, const std::string& body, const std::string& api_key,
               bool loopback, const OpenAiOptions& options) {
  HttpReply reply;
  CURL* curl = curl_easy_init();
  if (curl == nullptr) {
    reply.curl = CURLE_FAILED_INIT;
    reply.curl_error = "curl_easy_init failed";
    return reply;
  }
  char error_buffer[CURL_ERROR_SIZE] = {0};
  curl_slist* headers = nullptr;
  headers = curl_slist_append(headers, "Content-Type: application/json");
  headers = curl_slist_append(headers, "Accept: application/json");
  std::string auth;
  if (!api_key.empty()) {
    auth = "Authorization: Bearer " + api_key;
    headers = curl_slist_append(headers, auth.c_str());
  }
  curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
  curl_easy_setopt(curl, CURLOPT_PROTOCOLS_STR, "http,https");
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
  curl_easy_setopt(curl, CURLOPT_POSTFIELDS, body.data());
  curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, WriteBody);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &reply.body);
  curl_easy_setopt(curl, CURLOPT_HEADERFUNCTION, ReadHeader);
  curl_easy_setopt(curl, CURLOPT_HEADERDATA, &reply);
  curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, error_buffer);
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS,
                   static_cast<long>(options.connect_timeout.count()));
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, static_cast<long>(options.request_timeout.count()));
  curl_easy_setopt(curl, CURLOPT_ACCEPT_ENCODING, "");
  curl_easy_setopt(curl, CURLOPT_USERAGENT, "instructflow/0.1");
  // A local server is never reached through a proxy from the environment.
  if (loopback) curl_easy_setopt(curl, CURLOPT_NOPROXY, "*");
  reply.curl = curl_easy_perform(curl);
  if (reply.curl != CURLE_OK) {
    reply.curl_error = error_buffer[0] != '\0' ? error_buffer : curl_easy_strerror(reply.curl);
  } else {
    curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &reply.status);
  }
  curl_slist_free_all(headers);
  curl_easy_cleanup(curl);
  return reply;
}

std::string ContentText(const Json& content) {
  if (content.is_string()) return content.get<std::string>();
  std::string text;
  if (content.is_array()) {  // [{"type": "text", "text": "..."}]
    for (const auto& part : content) {
      if (part.is_object() && part.contains("text") && part["text"].is_string()) {
        text += part["text"].get<std::string>();
      }
    }
  }
  return text;  // null content (e.g. cut off by max_tokens) is empty text
}

std::int64_t IntOr(const Json& object, const char* key, std::int64_t fallback) {
  auto it = object.find(key);
  return it != object.end() && it->is_number_integer() ? it->get<std::int64_t>() : fallback;
}

}  // namespace

Result<ChatResponse> ParseChatCompletion(std::string_view body, std::string_view requested_model) {
  auto parsed = ParseJson(body, "chat completion reply");
  if (!parsed) {
    return MakeError(ErrorCode::kParse,
                     fmt::format("the server's reply is not JSON ({}); body starts: {}",
                                 parsed.error().ToString(), Snippet(body, 200)));
  }
  const Json& json = *parsed;
  if (!json.is_object()) {
    return MakeError(ErrorCode::kParse,
                     "the server's reply is not a JSON object: " + Snippet(body));
  }
  if (json.contains("error") && !json["error"].is_null()) {
    return MakeError(ErrorCode::kRejected,
                     "the server answered with an error: " + ServerMessage(body));
  }
  auto choices = json.find("choices");
  if (choices == json.end() || !choices->is_array() || choices->empty()) {
    return MakeError(ErrorCode::kParse, "the reply has no 'choices'", "reply.choices");
  }
  const Json& choice = (*choices)[0];
  ChatResponse response;
  if (auto message = choice.find("message"); message != choice.end() && message->is_object()) {
    if (auto content = message->find("content"); content != message->end()) {
      response.text = ContentText(*content);
    }
  } else if (choice.contains("text") && choice["text"].is_string()) {
    response.text = choice["text"];  // legacy completion-shaped choice
  } else {
    return MakeError(ErrorCode::kParse, "choices[0] has no 'message'", "reply.choices[0]");
  }
  response.finish_reason = choice.contains("finish_reason") && choice["finish_reason"].is_string()
                               ? choice["finish_reason"].get<std::string>()
                               : "unknown";
  response.model = json.contains("model") && json["model"].is_string() &&
                           !json["model"].get<std::string>().empty()
                       ? json["model"].get<std::string>()
                       : std::string(requested_model);
  if (auto usage = json.find("usage"); usage != json.end() && usage->is_object()) {
    response.usage.prompt_tokens = IntOr(*usage, "prompt_tokens", 0);
    response.usage.completion_tokens = IntOr(*usage, "completion_tokens", 0);
    response.usage.total_tokens = IntOr(
        *usage, "total_tokens", response.usage.prompt_tokens + response.usage.completion_tokens);
    response.usage.reported =
        usage->contains("prompt_tokens") || usage->contains("completion_tokens");
  }
  return response;
}

Result<std::unique_ptr<OpenAiProvider>> OpenAiProvider::Create(std::string model,
                                                               std::string base_url,
                                                               OpenAiOptions options) {
  if (model.empty()) {
    return MakeError(ErrorCode::kInvalidArgument, "openai provider: the model name is empty");
  }
  while (!base_url.empty() && base_url.back() == '/') base_url.pop_back();
  auto url = SplitUrl(base_url);
  if (!url || (url->scheme != "http" && url->scheme != "https")) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("openai provider: '{}' is not an http(s) URL "
                                 "(expected e.g. https://api.openai.com/v1 or "
                                 "http://localhost:8000/v1)",
                                 base_url));
  }
  const bool loopback = IsLoopback(url->host);
  if (url->scheme == "http" && !loopback) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("openai provider: plain HTTP is only allowed to localhost; use "
                                 "https:// for '{}'",
                                 url->host));
  }
  if (url->path.empty()) base_url += "/v1";
  std::string key;
  if (!options.api_key_env.empty()) {
    if (const char* value = std::getenv(options.api_key_env.c_str())) key = value;
  }
  if (key.empty() && !loopback) {
    return MakeError(
        ErrorCode::kInvalidArgument,
        fmt::format("openai provider: no API key for {} (set ${})", url->host,
                    options.api_key_env.empty() ? "OPENAI_API_KEY" : options.api_key_env));
  }
  InitCurlOnce();
  return std::unique_ptr<OpenAiProvider>(new OpenAiProvider(
      std::move(model), std::move(base_url), std::move(key), loopback, std::move(options)));
}

OpenAiProvider::OpenAiProvider(std::string model, std::string base_url, std::string api_key,
                               bool loopback, OpenAiOptions options)
    : model_(std::move(model)),
      base_url_(std::move(base_url)),
      api_key_(std::move(api_key)),
      loopback_(loopback),
      options_(std::move(options)) {
  if (!options_.sleep) {
    options_.sleep = [](std::chrono::milliseconds d) { std::this_thread::sleep_for(d); };
  }
}

Json OpenAiProvider::RequestBody(const std::vector<Message>& messages,
                                 const ChatOptions& options) const {
  Json wire = Json::array();
  for (const auto& m : messages) {
    Json item = {{"role", ToString(m.role)}};
    if (m.images.empty()) {
      item["content"] = m.text;
    } else {
      Json parts = Json::array();
      if (!m.text.empty()) parts.push_back({{"type", "text"}, {"text", m.text}});
      for (const auto& image : m.images) {
        parts.push_back(
            {{"type", "image_url"},
             {"image_url", {{"url", "data:" + image.mime_type + ";base64," + image.base64}}}});
      }
      item["content"] = std::move(parts);
    }
    wire.push_back(std::move(item));
  }
  Json body = {{"model", model_},
               {"messages", std::move(wire)},
               {"temperature", options.temperature},
               {"stream", false}};
  if (options.seed) body["seed"] = *options.seed;
  if (options.max_tokens) body["max_tokens"] = *options.max_tokens;
  if (!options.stop.empty()) body["stop"] = options.stop;
  return body;
}

Result<ChatResponse> OpenAiProvider::Chat(const std::vector<Message>& messages,
                                          const ChatOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::string url = base_url_ + "/chat/completions";
  const std::string body = RequestBody(messages, options).dump();
  const RetryPolicy& retry = options_.retry;
  auto backoff = retry.initial_backoff;
  Error last;
  for (int attempt = 1;; ++attempt) {
    HttpReply reply = Post(url, body, api_key_, loopback_, options_);
    bool retryable = false;
    if (reply.curl != CURLE_OK) {
      const bool timeout = reply.curl == CURLE_OPERATION_TIMEDOUT;
      last = Error{timeout ? ErrorCode::kTimeout : ErrorCode::kUnavailable,
                   fmt::format("{} {}: {}", url, timeout ? "timed out" : "could not be reached",
                               reply.curl_error),
                   {}};
      retryable = true;
    } else if (reply.status >= 200 && reply.status < 300) {
      auto response = ParseChatCompletion(reply.body, model_);
      if (!response) return std::unexpected(response.error().WithContext(url));
      response->attempts = attempt;
      response->latency_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      return response;
    } else if (reply.status == 429 || reply.status == 408 || reply.status >= 500) {
      last = Error{
          ErrorCode::kUnavailable,
          fmt::format("{} answered HTTP {}{}: {}", url, reply.status,
                      reply.status == 429 ? " (rate limited)" : "", ServerMessage(reply.body)),
          {}};
      retryable = true;
    } else {
      const std::string server = ServerMessage(reply.body);
      switch (reply.status) {
        case 400:
          return MakeError(ErrorCode::kInvalidArgument,
                           fmt::format("{} rejected the request as malformed (HTTP 400; e.g. the "
                                       "prompt exceeds the context or an option is unsupported): "
                                       "{}",
                                       url, server));
        case 401:
        case 403:
          return MakeError(
              ErrorCode::kRejected,
              fmt::format("{} refused the credentials (HTTP {}): {} (the key comes from ${})", url,
                          reply.status, server,
                          options_.api_key_env.empty() ? "OPENAI_API_KEY" : options_.api_key_env));
        case 404:
          return MakeError(ErrorCode::kNotFound,
                           fmt::format("{} answered HTTP 404: model '{}' or the endpoint does not "
                                       "exist (check the model name and that the base URL ends "
                                       "in /v1): {}",
                                       url, model_, server));
        default:
          return MakeError(ErrorCode::kRejected,
                           fmt::format("{} answered HTTP {}: {}", url, reply.status, server));
      }
    }
    if (!retryable || attempt > retry.max_retries) {
      if (attempt > 1) {
        last.message = fmt::format("gave up after {} attempts: {}", attempt, last.message);
      }
      return std::unexpected(last);
    }
    auto wait = std::min(backoff, retry.max_backoff);
    if (reply.retry_after)
      wait = std::max(wait, std::min(*reply.retry_after, retry.max_retry_after));
    options_.sleep(wait);
    backoff = std::chrono::milliseconds(
        static_cast<long long>(static_cast<double>(backoff.count()) * retry.multiplier));
  }
}

}  // namespace ifl::llm
