#include "core/json.h"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <system_error>
#include <unistd.h>

namespace ifl {

std::pair<int, int> LineColumn(std::string_view text, std::size_t offset) {
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

namespace {

template <typename J>
Result<J> ParseAs(std::string_view text, std::string_view source) {
  try {
    return J::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports the byte after the failure point; step back onto the bad byte
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    const auto [line, column] = LineColumn(text, offset);
    std::string what = e.what();
    // drop the "[json.exception.parse_error.101] parse error at line 1, column 2: " prefix
    if (auto pos = what.find(": "); pos != std::string::npos) what = what.substr(pos + 2);
    return MakeError(ErrorCode::kParse, what, fmt::format("{}:{}:{}", source, line, column));
  } catch (const nlohmann::json::exception& e) {
    // parse() also throws out_of_range for a number beyond a double ("1e400"); located at
    // the number, which the message quotes.
    std::string what = e.what();
    if (auto pos = what.find("] "); pos != std::string::npos) what = what.substr(pos + 2);
    std::size_t offset = 0;
    if (const auto open = what.find('\''), close = what.rfind('\'');
        open != std::string::npos && close > open) {
      offset = text.find(std::string_view(what).substr(open + 1, close - open - 1));
      if (offset == std::string_view::npos) offset = 0;
    }
    const auto [line, column] = LineColumn(text, offset);
    return MakeError(ErrorCode::kParse, what, fmt::format("{}:{}:{}", source, line, column));
  }
}

}  // namespace

Result<Json> ParseJson(std::string_view text, std::string_view source) {
  return ParseAs<Json>(text, source);
}

Result<OrderedJson> ParseOrderedJson(std::string_view text, std::string_view source) {
  return ParseAs<OrderedJson>(text, source);
}

Result<std::string> ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::error_code ec;
    const bool exists = std::filesystem::exists(path, ec);
    return MakeError(exists ? ErrorCode::kIo : ErrorCode::kNotFound,
                     exists ? "cannot read file" : "no such file", path.string());
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Result<Json> ReadJsonFile(const std::filesystem::path& path) {
  IFL_ASSIGN_OR_RETURN(const std::string text, ReadFile(path));
  return ParseJson(text, path.string());
}

Status WriteFileAtomic(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path tmp =
      path.string() + fmt::format(".tmp.{}", static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return MakeError(ErrorCode::kIo, "cannot create file", tmp.string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) return MakeError(ErrorCode::kIo, "write failed", tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return MakeError(ErrorCode::kIo, "cannot replace file: " + ec.message(), path.string());
  }
  return {};
}

}  // namespace ifl
