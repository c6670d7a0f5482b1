// The identity of one benchmark episode: (task, method, seed). Keys order by task, then
// method, then seed, and print as "task/method/seed".
#pragma once

#include <compare>
#include <cstdint>
#include <string>

namespace ifl::eval {

struct EpisodeKey {
  std::string task;    // "pyramid"
  std::string method;  // "instructflow"
  int seed = 0;        // 1..10 in the paper grid

  auto operator<=>(const EpisodeKey&) const = default;
  bool operator==(const EpisodeKey&) const = default;

  // "pyramid/instructflow/3".
  std::string ToString() const;
  // A hash that is the same on every platform and run (FNV-1a over "task\0method\0seed"),
  // used for the shard partition; std::hash is not stable across builds.
  std::uint64_t StableHash() const;
};

}  // namespace ifl::eval
