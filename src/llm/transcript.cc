#include "llm/transcript.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>

namespace ifl::llm {

std::string TranscriptLine(const TranscriptEntry& entry) {
  Json json = {{"request", entry.request}, {"response", ResponseToJson(entry.response)}};
  if (!entry.role.empty()) json["role"] = entry.role;
  if (!entry.episode.empty()) json["episode"] = entry.episode;
  return json.dump();
}

Result<Json> NormaliseRequest(const Json& request, std::string_view where) {
  IFL_ASSIGN_OR_RETURN(auto model, Field<std::string>(request, "model", where));
  auto messages_it = request.find("messages");
  if (messages_it == request.end()) {
    return MakeError(ErrorCode::kParse, "missing field 'messages'", std::string(where));
  }
  IFL_ASSIGN_OR_RETURN(auto messages,
                       MessagesFromJson(*messages_it, fmt::format("{}.messages", where)));
  ChatOptions options;
  if (auto it = request.find("options"); it != request.end()) {
    IFL_ASSIGN_OR_RETURN(options, OptionsFromJson(*it, fmt::format("{}.options", where)));
  }
  return RequestToJson(model, messages, options);
}

Result<std::vector<TranscriptEntry>> ReadTranscript(const std::filesystem::path& path) {
  IFL_ASSIGN_OR_RETURN(auto text, ReadFile(path));
  std::vector<TranscriptEntry> entries;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = fmt::format("{}:{}", path.string(), number);
    auto json = ParseJson(line, where);
    if (!json) return std::unexpected(json.error());
    TranscriptEntry entry;
    entry.line = number;
    auto request = json->find("request");
    auto response = json->find("response");
    if (request == json->end() || response == json->end()) {
      return MakeError(ErrorCode::kParse, "a transcript line needs 'request' and 'response'",
                       where);
    }
    IFL_ASSIGN_OR_RETURN(entry.request, NormaliseRequest(*request, where + ": request"));
    IFL_ASSIGN_OR_RETURN(entry.response, ResponseFromJson(*response, where + ": response"));
    // Informational tags, but a tag of another type is a malformed line, not a crash.
    if (json->contains("role")) {
      IFL_ASSIGN_OR_RETURN(entry.role, Field<std::string>(*json, "role", where));
    }
    if (json->contains("episode")) {
      IFL_ASSIGN_OR_RETURN(entry.episode, Field<std::string>(*json, "episode", where));
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

Status TranscriptWriter::Append(const TranscriptEntry& entry) {
  const std::string line = TranscriptLine(entry) + "\n";
  std::lock_guard lock(mutex_);
  if (path_.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(path_.parent_path(), ec);
  }
  // O_APPEND and one write() per line: concurrent processes interleave whole lines.
  const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) {
    return MakeError(ErrorCode::kIo,
                     fmt::format("cannot open transcript: {}", std::strerror(errno)),
                     path_.string());
  }
  std::size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd, line.data() + written, line.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      return MakeError(ErrorCode::kIo,
                       fmt::format("cannot append to transcript: {}", std::strerror(err)),
                       path_.string());
    }
    written += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return {};
}

}  // namespace ifl::llm
