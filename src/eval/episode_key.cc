#include "eval/episode_key.h"

#include <fmt/core.h>

#include <cmath>

namespace ifl::eval {

std::string NoiseCondition::ToString() const {
  if (IsClean()) return "clean";
  std::string out;
  if (pose_sigma != 0.0) out = fmt::format("pose={}", pose_sigma);
  if (feedback != FeedbackNoise::kNone) {
    out += fmt::format("{}feedback={}", out.empty() ? "" : ",", eval::ToString(feedback));
  }
  return out;
}

Json NoiseCondition::ToJson() const {
  return Json{{"pose_sigma", pose_sigma}, {"feedback", std::string(eval::ToString(feedback))}};
}

Result<NoiseCondition> NoiseConditionFromJson(const Json* noise, std::string_view where) {
  NoiseCondition c;
  if (noise == nullptr || noise->is_null()) return c;
  auto error = [&](std::string_view path, std::string message) {
    return MakeError(ErrorCode::kParse, std::move(message), fmt::format("{}{}", where, path));
  };
  if (!noise->is_object()) return error("", "expected an object {pose_sigma, feedback}");
  for (const auto& [field, value] : noise->items()) {
    if (field != "pose_sigma" && field != "feedback") {
      return error("/" + field, "unknown field (pose_sigma, feedback)");
    }
  }
  if (auto it = noise->find("pose_sigma"); it != noise->end() && !it->is_null()) {
    if (!it->is_number()) return error("/pose_sigma", "expected a number");
    c.pose_sigma = it->get<double>();
    if (!std::isfinite(c.pose_sigma) || c.pose_sigma < 0) {
      return error("/pose_sigma", fmt::format("must be a finite number >= 0, got {}", it->dump()));
    }
  }
  if (auto it = noise->find("feedback"); it != noise->end() && !it->is_null()) {
    if (!it->is_string()) return error("/feedback", "expected a string");
    auto kind = ParseFeedbackNoise(it->get<std::string>());
    if (!kind) return error("/feedback", kind.error().message);
    c.feedback = *kind;
  }
  return c;
}

std::string EpisodeKey::ToString() const {
  if (noise.IsClean()) return fmt::format("{}/{}/{}", task, method, seed);
  return fmt::format("{}/{}/{}@{}", task, method, seed, noise.ToString());
}

std::uint64_t EpisodeKey::StableHash() const {
  constexpr std::uint64_t kOffset = 14695981039346656037ull;
  constexpr std::uint64_t kPrime = 1099511628211ull;
  std::uint64_t h = kOffset;
  auto mix = [&](std::string_view bytes) {
    for (unsigned char c : bytes) {
      h ^= c;
      h *= kPrime;
    }
    h ^= 0;  // separator byte
    h *= kPrime;
  };
  mix(task);
  mix(method);
  mix(std::to_string(seed));
  if (!noise.IsClean()) mix(noise.ToString());
  return h;
}

}  // namespace ifl::eval
