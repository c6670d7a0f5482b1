// The identity of one benchmark episode: (task, method, seed) under a noise condition (the
// pose-noise sigma and the feedback-noise kind of the robustness experiments, Tables 3 and 4).
// Keys order by task, method, seed, then condition, and print as "task/method/seed", with
// "@pose=0.01,feedback=incorrect" appended for a noisy condition.
#pragma once

#include <compare>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/json.h"
#include "eval/feedback_noise.h"

namespace ifl::eval {

// What an episode's agents see differs from the truth by: Gaussian noise of `pose_sigma`
// (metres; canvas units for drawing) on the observed object positions, and/or a feedback
// transform (eval/feedback_noise.h). The default is the clean condition of Tables 1, 2, 6, 7.
struct NoiseCondition {
  double pose_sigma = 0.0;  // finite and >= 0 (the parsers refuse anything else)
  FeedbackNoise feedback = FeedbackNoise::kNone;

  auto operator<=>(const NoiseCondition&) const = default;
  bool operator==(const NoiseCondition&) const = default;

  bool IsClean() const { return pose_sigma == 0.0 && feedback == FeedbackNoise::kNone; }
  // "clean", "pose=0.01", "feedback=incorrect", "pose=0.01,feedback=incomplete". Sigma is
  // printed in its shortest round-trip form, so equal sigmas print alike.
  std::string ToString() const;
  // The record's "noise" object: {"pose_sigma": 0.01, "feedback": "incorrect"}.
  Json ToJson() const;
};

// Reads a record's "noise" value (`path` locates errors, e.g. "ep.json: /noise"): absent or
// null is clean; otherwise an object with optional "pose_sigma" (a number >= 0) and
// "feedback" ("none", "incorrect", "incomplete").
Result<NoiseCondition> NoiseConditionFromJson(const Json* noise, std::string_view where);

struct EpisodeKey {
  std::string task;           // "pyramid"
  std::string method;         // "instructflow"
  int seed = 0;               // 1..10 in the paper grid
  NoiseCondition noise = {};  // clean unless a robustness run

  auto operator<=>(const EpisodeKey&) const = default;
  bool operator==(const EpisodeKey&) const = default;

  // "pyramid/instructflow/3", or "pyramid/instructflow/3@pose=0.02" under noise.
  std::string ToString() const;
  // A hash that is the same on every platform and run (FNV-1a over "task\0method\0seed\0",
  // then the condition's text for a noisy condition, so clean keys hash as before the
  // condition existed), used for the shard partition; std::hash is not stable across builds.
  std::uint64_t StableHash() const;
};

}  // namespace ifl::eval
