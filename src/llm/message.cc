#include "llm/message.h"

#include <fmt/format.h>

namespace ifl::llm {

std::string_view ToString(Role role) {
  switch (role) {
    case Role::kSystem:
      return "system";
    case Role::kUser:
      return "user";
    case Role::kAssistant:
      return "assistant";
  }
  return "user";
}

Result<Role> ParseRole(std::string_view text) {
  if (text == "system") return Role::kSystem;
  if (text == "user") return Role::kUser;
  if (text == "assistant") return Role::kAssistant;
  return MakeError(ErrorCode::kParse,
                   fmt::format("unknown role '{}' (expected system, user or assistant)", text));
}

Json ToJson(const Message& message) {
  Json json = {{"role", ToString(message.role)}, {"content", message.text}};
  if (!message.images.empty()) {
    Json images = Json::array();
    for (const auto& image : message.images) {
      images.push_back({{"mime_type", image.mime_type}, {"data", image.base64}});
    }
    json["images"] = std::move(images);
  }
  return json;
}

Result<Message> MessageFromJson(const Json& json, std::string_view where) {
  Message message;
  IFL_ASSIGN_OR_RETURN(auto role, Field<std::string>(json, "role", where));
  auto parsed = ParseRole(role);
  if (!parsed) return MakeError(ErrorCode::kParse, parsed.error().message, std::string(where));
  message.role = *parsed;
  IFL_ASSIGN_OR_RETURN(message.text, Field<std::string>(json, "content", where));
  if (auto it = json.find("images"); it != json.end()) {
    if (!it->is_array()) {
      return MakeError(ErrorCode::kParse, "'images' must be an array", std::string(where));
    }
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::string at = fmt::format("{}.images[{}]", where, i);
      Image image;
      IFL_ASSIGN_OR_RETURN(image.mime_type, Field<std::string>((*it)[i], "mime_type", at));
      IFL_ASSIGN_OR_RETURN(image.base64, Field<std::string>((*it)[i], "data", at));
      message.images.push_back(std::move(image));
    }
  }
  return message;
}

Json ToJson(const std::vector<Message>& messages) {
  Json json = Json::array();
  for (const auto& m : messages) json.push_back(ToJson(m));
  return json;
}

Result<std::vector<Message>> MessagesFromJson(const Json& json, std::string_view where) {
  if (!json.is_array()) {
    return MakeError(ErrorCode::kParse, "'messages' must be an array", std::string(where));
  }
  std::vector<Message> messages;
  for (std::size_t i = 0; i < json.size(); ++i) {
    IFL_ASSIGN_OR_RETURN(auto m, MessageFromJson(json[i], fmt::format("{}[{}]", where, i)));
    messages.push_back(std::move(m));
  }
  return messages;
}

std::string EncodeBase64(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

Result<std::string> DecodeBase64(std::string_view text) {
  while (!text.empty() && text.back() == '=') text.remove_suffix(1);
  if (text.size() % 4 == 1) {
    return MakeError(ErrorCode::kParse, "base64 text of an impossible length");
  }
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  out.reserve(text.size() * 3 / 4);
  unsigned bits = 0;
  int count = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const int v = value(text[i]);
    if (v < 0) {
      return MakeError(ErrorCode::kParse, fmt::format("invalid base64 character at offset {}", i));
    }
    bits = (bits << 6) | static_cast<unsigned>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out += static_cast<char>((bits >> count) & 0xff);
    }
  }
  return out;
}

}  // namespace ifl::llm
