#include "eval/grid.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "core/rng.h"

namespace ifl::eval {

namespace {

std::vector<std::string_view> SplitComma(std::string_view s) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = s.find(',', start);
    std::string_view part =
        s.substr(start, comma == std::string_view::npos ? s.npos : comma - start);
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
    while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
    parts.push_back(part);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return parts;
}

Result<int> ParseInt(std::string_view text, std::string_view where) {
  int value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || value < 0) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("'{}' is not a non-negative integer", text), std::string(where));
  }
  return value;
}

}  // namespace

const std::vector<TaskInfo>& PaperTasks() {
  static const std::vector<TaskInfo> tasks = {{"star", "paper"},        {"arrow", "paper"},
                                              {"letters", "paper"},     {"enclosed", "paper"},
                                              {"pyramid", "paper"},     {"line", "paper"},
                                              {"packing", "paper"},     {"unstack", "paper"},
                                              {"ycb-packing", "paper"}, {"ycb-stacking", "paper"}};
  return tasks;
}

std::vector<int> PaperSeeds() { return {1, 2, 3, 4, 5, 6, 7, 8, 9, 10}; }

Result<std::vector<std::string>> ParseNameList(std::string_view spec, std::string_view what) {
  std::vector<std::string> names;
  std::set<std::string_view> seen;
  for (std::string_view part : SplitComma(spec)) {
    if (part.empty()) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("empty name in the {} list '{}'", what, spec));
    }
    if (!seen.insert(part).second) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("{} '{}' is listed twice", what, part));
    }
    names.emplace_back(part);
  }
  return names;
}

Result<std::vector<std::string>> SelectTasks(std::string_view spec,
                                             const std::vector<TaskInfo>& catalogue) {
  std::vector<std::string> out;
  if (spec == "all") {
    for (const auto& t : catalogue) out.push_back(t.name);
    return out;
  }
  std::set<std::string> suites;
  for (const auto& t : catalogue) suites.insert(t.suite);
  if (suites.contains(std::string(spec))) {
    for (const auto& t : catalogue) {
      if (t.suite == spec) out.push_back(t.name);
    }
    return out;
  }
  IFL_ASSIGN_OR_RETURN(auto names, ParseNameList(spec, "task"));
  for (const auto& name : names) {
    const bool known = std::any_of(catalogue.begin(), catalogue.end(),
                                   [&](const TaskInfo& t) { return t.name == name; });
    if (!known) {
      std::string valid;
      for (const auto& t : catalogue) valid += (valid.empty() ? "" : ", ") + t.name;
      return MakeError(ErrorCode::kNotFound,
                       fmt::format("unknown task '{}' (tasks: {}; or all, {})", name, valid,
                                   fmt::join(suites, ", ")));
    }
  }
  return names;
}

Result<std::vector<int>> ParseSeeds(std::string_view spec) {
  std::vector<int> seeds;
  std::set<int> seen;
  for (std::string_view part : SplitComma(spec)) {
    const std::string where = fmt::format("--seeds '{}'", spec);
    int lo = 0, hi = 0;
    if (const auto dash = part.find('-'); dash != std::string_view::npos) {
      IFL_ASSIGN_OR_RETURN(lo, ParseInt(part.substr(0, dash), where));
      IFL_ASSIGN_OR_RETURN(hi, ParseInt(part.substr(dash + 1), where));
      if (hi < lo) {
        return MakeError(ErrorCode::kInvalidArgument,
                         fmt::format("range '{}' runs backwards", part), where);
      }
    } else {
      IFL_ASSIGN_OR_RETURN(lo, ParseInt(part, where));
      hi = lo;
    }
    for (int s = lo; s <= hi; ++s) {
      if (!seen.insert(s).second) {
        return MakeError(ErrorCode::kInvalidArgument, fmt::format("seed {} is listed twice", s),
                         where);
      }
      seeds.push_back(s);
    }
  }
  return seeds;
}

Result<std::vector<double>> ParsePoseNoise(std::string_view spec) {
  std::vector<double> sigmas;
  const std::string where = fmt::format("--pose-noise '{}'", spec);
  for (std::string_view part : SplitComma(spec)) {
    double sigma = 0.0;
    auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), sigma);
    if (part.empty() || ec != std::errc() || ptr != part.data() + part.size() ||
        !std::isfinite(sigma) || sigma < 0) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("'{}' is not a noise sigma (a number >= 0, in metres)", part),
                       where);
    }
    if (std::find(sigmas.begin(), sigmas.end(), sigma) != sigmas.end()) {
      return MakeError(ErrorCode::kInvalidArgument, fmt::format("sigma {} is listed twice", sigma),
                       where);
    }
    sigmas.push_back(sigma);
  }
  return sigmas;
}

Result<std::vector<FeedbackNoise>> ParseFeedbackNoiseList(std::string_view spec) {
  std::vector<FeedbackNoise> kinds;
  IFL_ASSIGN_OR_RETURN(auto names, ParseNameList(spec, "feedback noise"));
  for (const auto& name : names) {
    auto kind = ParseFeedbackNoise(name);
    if (!kind) {
      return std::unexpected(kind.error().WithContext(fmt::format("--feedback-noise '{}'", spec)));
    }
    kinds.push_back(*kind);
  }
  return kinds;
}

std::vector<NoiseCondition> NoiseConditions(const std::vector<double>& sigmas,
                                            const std::vector<FeedbackNoise>& kinds) {
  std::vector<NoiseCondition> conditions;
  for (double sigma : sigmas) {
    for (FeedbackNoise kind : kinds) conditions.push_back(NoiseCondition{sigma, kind});
  }
  return conditions;
}

bool Shard::Contains(const EpisodeKey& key) const {
  const std::uint64_t h = MixSeed(key.StableHash(), 0x5eed5eedull);
  return static_cast<int>(h % static_cast<std::uint64_t>(count)) == index - 1;
}

Result<Shard> ParseShard(std::string_view spec) {
  const auto slash = spec.find('/');
  const std::string where = fmt::format("--shard '{}'", spec);
  if (slash == std::string_view::npos) {
    return MakeError(ErrorCode::kInvalidArgument, "expected i/N, for example 2/4", where);
  }
  IFL_ASSIGN_OR_RETURN(int i, ParseInt(spec.substr(0, slash), where));
  IFL_ASSIGN_OR_RETURN(int n, ParseInt(spec.substr(slash + 1), where));
  if (n < 1 || i < 1 || i > n) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("shard index must be in 1..N, got {}/{}", i, n), where);
  }
  return Shard{i, n};
}

std::vector<EpisodeKey> Grid::Keys() const {
  std::vector<EpisodeKey> keys;
  keys.reserve(size());
  for (const auto& t : tasks) {
    for (const auto& m : methods) {
      for (const auto& c : conditions) {
        for (int s : seeds) keys.push_back(EpisodeKey{t, m, s, c});
      }
    }
  }
  return keys;
}

std::vector<EpisodeKey> Grid::Keys(const Shard& shard) const {
  std::vector<EpisodeKey> keys = Keys();
  std::erase_if(keys, [&](const EpisodeKey& k) { return !shard.Contains(k); });
  return keys;
}

}  // namespace ifl::eval
