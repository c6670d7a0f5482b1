#include "core/bounded_read.h"

#include <fmt/format.h>

#include <fstream>
#include <system_error>

namespace ifl {

namespace {
std::string SizeText(std::size_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return fmt::format("{} MiB", bytes >> 20);
  if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return fmt::format("{} KiB", bytes >> 10);
  return fmt::format("{} bytes", bytes);
}
}  // namespace

Result<std::string> ReadBoundedFile(const std::filesystem::path& path, std::size_t max_bytes,
                                    std::string_view what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    return MakeError(ErrorCode::kNotFound, "no such file", path.string());
  }
  if (std::filesystem::is_directory(status)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("is a directory, not a {} file", what), path.string());
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return MakeError(ErrorCode::kIo, "cannot read file", path.string());
  std::string text;
  char chunk[1 << 16];
  while (in) {
    in.read(chunk, sizeof chunk);
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      return MakeError(
          ErrorCode::kInvalidArgument,
          fmt::format("larger than the {} limit for a {} file", SizeText(max_bytes), what),
          path.string());
    }
  }
  if (in.bad()) return MakeError(ErrorCode::kIo, "cannot read file", path.string());
  return text;
}

}  // namespace ifl
