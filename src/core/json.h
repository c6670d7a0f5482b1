// JSON and file helpers on nlohmann-json. Parse errors come back as located Errors
// ("scene.json:4:17: ..."), never as exceptions.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <string_view>

#include "core/error.h"

namespace ifl {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

// Parses `text`; on failure the error's `where` is "<source>:<line>:<column>".
Result<Json> ParseJson(std::string_view text, std::string_view source);
Result<OrderedJson> ParseOrderedJson(std::string_view text, std::string_view source);

Result<std::string> ReadFile(const std::filesystem::path& path);
Result<Json> ReadJsonFile(const std::filesystem::path& path);

// Writes through a temporary file in the same directory and renames it over `path`, so a
// reader never sees a half-written file and a crash never truncates an existing one.
Status WriteFileAtomic(const std::filesystem::path& path, std::string_view content);

// Line and column (both 1-based) of byte `offset` in `text`.
std::pair<int, int> LineColumn(std::string_view text, std::size_t offset);

// Typed field access with a located message: Field<double>(j, "x", "plan[2]").
template <typename T>
Result<T> Field(const Json& object, std::string_view key, std::string_view where) {
  if (!object.is_object()) {
    return MakeError(ErrorCode::kParse, "expected an object", std::string(where));
  }
  auto it = object.find(key);
  if (it == object.end()) {
    return MakeError(ErrorCode::kParse, "missing field '" + std::string(key) + "'",
                     std::string(where));
  }
  try {
    return it->get<T>();
  } catch (const Json::exception& e) {
    return MakeError(ErrorCode::kParse,
                     "field '" + std::string(key) + "' has the wrong type (" + it->type_name() + ")",
                     std::string(where));
  }
}

}  // namespace ifl
