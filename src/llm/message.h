// A chat message: a role, its text and optional images (PNG, base64) for vision models,
// plus the JSON form shared by transcripts, the cache key, exchange and command providers.
#pragma once

#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"

namespace ifl::llm {

enum class Role { kSystem, kUser, kAssistant };

std::string_view ToString(Role role);
Result<Role> ParseRole(std::string_view text);

// An image attached to a message, as the model receives it.
struct Image {
  std::string mime_type = "image/png";
  std::string base64;  // the encoded bytes, without a "data:" prefix

  bool operator==(const Image&) const = default;
};

struct Message {
  Role role = Role::kUser;
  std::string text;
  std::vector<Image> images;

  static Message System(std::string text) { return {Role::kSystem, std::move(text), {}}; }
  static Message User(std::string text, std::vector<Image> images = {}) {
    return {Role::kUser, std::move(text), std::move(images)};
  }
  static Message Assistant(std::string text) { return {Role::kAssistant, std::move(text), {}}; }

  bool operator==(const Message&) const = default;
};

// {"role": "user", "content": "...", "images": [{"mime_type": ..., "data": ...}]}
// ("images" only when there are some).
Json ToJson(const Message& message);
// `where` prefixes error locations, e.g. "line 3: request.messages[1]".
Result<Message> MessageFromJson(const Json& json, std::string_view where);

Json ToJson(const std::vector<Message>& messages);
Result<std::vector<Message>> MessagesFromJson(const Json& json, std::string_view where);

// Base64 (RFC 4648, with padding) of raw bytes, for attaching a PNG read from disk.
std::string EncodeBase64(std::string_view bytes);
// The bytes of RFC 4648 base64 text (padding optional, no whitespace); an invalid character
// or length is an error.
Result<std::string> DecodeBase64(std::string_view text);

}  // namespace ifl::llm
