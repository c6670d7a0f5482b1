#include "eval/episode_key.h"

#include <fmt/core.h>

namespace ifl::eval {

std::string EpisodeKey::ToString() const { return fmt::format("{}/{}/{}", task, method, seed); }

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
  return h;
}

}  // namespace ifl::eval
