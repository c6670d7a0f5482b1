#include "llm/exchange_provider.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <thread>

namespace ifl::llm {
namespace {

// Reads `path` once it exists and its size and mtime have held still for one poll, so an
// editor or agent writing it in pieces is not read half way.
Result<std::string> ReadWhenStable(const std::filesystem::path& path,
                                   std::chrono::milliseconds poll) {
  std::error_code ec;
  auto size = std::filesystem::file_size(path, ec);
  auto mtime = std::filesystem::last_write_time(path, ec);
  for (;;) {
    std::this_thread::sleep_for(poll);
    const auto size2 = std::filesystem::file_size(path, ec);
    const auto mtime2 = std::filesystem::last_write_time(path, ec);
    if (ec) return MakeError(ErrorCode::kIo, "response file vanished", path.string());
    if (size2 == size && mtime2 == mtime) break;
    size = size2, mtime = mtime2;
  }
  return ReadFile(path);
}

// The offset of the first byte that is not part of well-formed UTF-8 (no overlong forms, no
// surrogates, nothing above U+10FFFF), or npos. The answer goes into JSON (transcripts, the
// episode record), whose writer throws on such a byte.
std::size_t InvalidUtf8At(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t n = 0;                   // continuation bytes
    unsigned char lo = 0x80, hi = 0xBF;  // bounds of the first of them
    if (c >= 0xC2 && c <= 0xDF) {
      n = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 2;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 3;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return i;
    }
    if (i + n >= text.size()) return i;  // cut short
    for (std::size_t k = 1; k <= n; ++k) {
      const auto b = static_cast<unsigned char>(text[i + k]);
      if (k == 1 ? (b < lo || b > hi) : (b < 0x80 || b > 0xBF)) return i;
    }
    i += n + 1;
  }
  return std::string_view::npos;
}

Status CheckUtf8(std::string_view text, const std::filesystem::path& path) {
  const std::size_t bad = InvalidUtf8At(text);
  if (bad == std::string_view::npos) return {};
  return MakeError(ErrorCode::kParse,
                   fmt::format("the file is not valid UTF-8 (byte {} of {})", bad, text.size()),
                   path.string());
}

}  // namespace

std::string ExchangeProvider::Stem(int n) { return fmt::format("{:04d}", n); }

Result<std::unique_ptr<ExchangeProvider>> ExchangeProvider::Open(const std::filesystem::path& dir,
                                                                 ExchangeOptions options) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    return MakeError(ErrorCode::kIo, "cannot create the exchange directory: " + ec.message(),
                     dir.string());
  }
  int highest = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 5 && name[4] == '.' && std::isdigit(static_cast<unsigned char>(name[0]))) {
      try {
        highest = std::max(highest, std::stoi(name.substr(0, 4)));
      } catch (const std::exception&) {
      }
    }
  }
  return std::unique_ptr<ExchangeProvider>(
      new ExchangeProvider(dir, std::move(options), highest + 1));
}

std::string ExchangeImageFileName(int number, std::size_t message, std::size_t image,
                                  std::string_view mime_type) {
  std::string_view ext = "bin";
  if (mime_type == "image/png") ext = "png";
  if (mime_type == "image/jpeg") ext = "jpg";
  return fmt::format("{}.message-{}.image-{}.{}", ExchangeProvider::Stem(number), message, image,
                     ext);
}

std::string RenderPromptMarkdown(int number, const std::vector<Message>& messages,
                                 const ChatOptions& options, std::string_view response_file) {
  std::string out = fmt::format("# Request {}\n\n", ExchangeProvider::Stem(number));
  out += fmt::format(
      "You are the model. Answer the last message and write your answer, and nothing else, "
      "to `{}` in this directory (write a temporary file, then rename it).\n\n",
      response_file);
  if (!options.role.empty()) out += fmt::format("- agent role: {}\n", options.role);
  if (!options.episode.empty()) out += fmt::format("- episode: {}\n", options.episode);
  out += fmt::format("- temperature: {}\n", options.temperature);
  if (options.max_tokens) out += fmt::format("- max tokens: {}\n", *options.max_tokens);
  for (std::size_t i = 0; i < messages.size(); ++i) {
    const Message& m = messages[i];
    out += fmt::format("\n## Message {} ({})\n\n", i, ToString(m.role));
    // A fence longer than any backtick run inside keeps the text verbatim.
    std::size_t run = 0, longest = 0;
    for (char c : m.text) {
      run = c == '`' ? run + 1 : 0;
      longest = std::max(longest, run);
    }
    const std::string fence(std::max<std::size_t>(3, longest + 1), '`');
    out += fence + "text\n" + m.text + (m.text.ends_with('\n') ? "" : "\n") + fence + "\n";
    for (std::size_t k = 0; k < m.images.size(); ++k) {
      out += fmt::format(
          "\n(image {}: {}, {} base64 characters, in the request JSON at "
          "messages[{}].images[{}]; decoded: `{}`)\n",
          k, m.images[k].mime_type, m.images[k].base64.size(), i, k,
          ExchangeImageFileName(number, i, k, m.images[k].mime_type));
    }
  }
  return out;
}

Result<int> ExchangeProvider::ClaimNumber() {
  std::lock_guard lock(mutex_);
  for (;; ++next_) {
    // Creating the prompt file exclusively claims the number, also against other providers
    // on this directory (a judge beside the planner, parallel episodes, other processes).
    const auto path = dir_ / (Stem(next_) + ".prompt.md");
    const int fd = ::open(path.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::close(fd);
      return next_++;
    }
    if (errno != EEXIST) {
      return MakeError(ErrorCode::kIo,
                       fmt::format("cannot create a request file: {}", std::strerror(errno)),
                       path.string());
    }
  }
}

Result<ChatResponse> ExchangeProvider::Chat(const std::vector<Message>& messages,
                                            const ChatOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  IFL_ASSIGN_OR_RETURN(const int number, ClaimNumber());
  const std::string stem = Stem(number);
  const auto response_path = dir_ / (stem + ".response.md");
  const auto error_path = dir_ / (stem + ".error.md");
  Json request = RequestToJson(options_.model, messages, options);
  request["id"] = stem;
  request["response_file"] = response_path.filename().string();
  if (!options.role.empty()) request["role"] = options.role;
  if (!options.episode.empty()) request["episode"] = options.episode;
  // The pictures as files a person or an agent can open, before the request that names them.
  for (std::size_t i = 0; i < messages.size(); ++i) {
    for (std::size_t k = 0; k < messages[i].images.size(); ++k) {
      const Image& image = messages[i].images[k];
      const std::string file = ExchangeImageFileName(number, i, k, image.mime_type);
      auto bytes = DecodeBase64(image.base64);
      if (!bytes) {
        return MakeError(ErrorCode::kInvalidArgument,
                         fmt::format("image {} of message {}: {}", k, i, bytes.error().message),
                         (dir_ / file).string());
      }
      IFL_TRY(WriteFileAtomic(dir_ / file, *bytes));
      request["messages"][i]["images"][k]["file"] = file;
    }
  }
  // The prompt first, the request last: request.json appearing means both are complete.
  IFL_TRY(WriteFileAtomic(
      dir_ / (stem + ".prompt.md"),
      RenderPromptMarkdown(number, messages, options, response_path.filename().string())));
  IFL_TRY(WriteFileAtomic(dir_ / (stem + ".request.json"), request.dump(2) + "\n"));
  const auto deadline = start + options_.timeout;
  if (options_.on_wait) {
    options_.on_wait(fmt::format("waiting for {} (prompt: {}; or write {} to fail the call)",
                                 response_path.string(), (dir_ / (stem + ".prompt.md")).string(),
                                 error_path.filename().string()));
  }
  for (;;) {
    std::error_code ec;
    if (std::filesystem::exists(response_path, ec)) {
      IFL_ASSIGN_OR_RETURN(auto text, ReadWhenStable(response_path, options_.poll_interval));
      IFL_TRY(CheckUtf8(text, response_path));
      if (text.ends_with("\r\n")) {
        text.resize(text.size() - 2);
      } else if (text.ends_with('\n')) {
        text.pop_back();
      }
      ChatResponse response;
      response.text = std::move(text);
      response.model = options_.model;
      response.finish_reason = "stop";
      response.latency_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      return response;
    }
    if (std::filesystem::exists(error_path, ec)) {
      IFL_ASSIGN_OR_RETURN(auto text, ReadWhenStable(error_path, options_.poll_interval));
      IFL_TRY(CheckUtf8(text, error_path));
      return MakeError(ErrorCode::kRejected, "the exchange answered with an error: " + text,
                       error_path.string());
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      return MakeError(ErrorCode::kTimeout,
                       fmt::format("no answer within {} ms (waited for {})",
                                   options_.timeout.count(), response_path.string()));
    }
    std::this_thread::sleep_for(options_.poll_interval);
  }
}

}  // namespace ifl::llm
