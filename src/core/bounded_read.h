// Reading a user-named input file with a size cap: a directory, a device that never ends
// (/dev/zero) or a huge file is a one-line error instead of unbounded host memory.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "core/error.h"

namespace ifl {

// The whole file, at most `max_bytes` long. Errors (where = the path): no such file, a
// directory, unreadable, longer than `max_bytes` ("larger than the 1 MiB limit for <what>").
Result<std::string> ReadBoundedFile(const std::filesystem::path& path, std::size_t max_bytes,
                                    std::string_view what);

}  // namespace ifl
