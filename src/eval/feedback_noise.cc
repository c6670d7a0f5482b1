#include "eval/feedback_noise.h"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <map>
#include <optional>
#include <regex>
#include <vector>

#include "core/check.h"

namespace ifl::eval {

namespace {

const std::regex& IdPattern() {
  static const std::regex pattern(R"(\bobject_(\d+)\b)");
  return pattern;
}

// Distinct ids in order of first appearance.
std::vector<std::string> IdsIn(std::string_view text) {
  std::vector<std::string> ids;
  const std::string s(text);
  for (auto it = std::sregex_iterator(s.begin(), s.end(), IdPattern());
       it != std::sregex_iterator(); ++it) {
    std::string id = it->str();
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(std::move(id));
  }
  return ids;
}

int IdNumber(const std::string& id) {
  int n = -1;
  const auto digits = id.find_last_of('_');
  if (digits != std::string::npos) {
    std::from_chars(id.data() + digits + 1, id.data() + id.size(), n);
  }
  return n;
}

// Replaces every id with mapping.at(id) (ids not in the map stay).
std::string ReplaceIds(const std::string& text, const std::map<std::string, std::string>& map) {
  std::string out;
  std::size_t last = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), IdPattern());
       it != std::sregex_iterator(); ++it) {
    out.append(text, last, static_cast<std::size_t>(it->position()) - last);
    auto found = map.find(it->str());
    out += found != map.end() ? found->second : it->str();
    last = static_cast<std::size_t>(it->position() + it->length());
  }
  out.append(text, last);
  return out;
}

std::string Incorrect(std::string_view feedback, double rate,
                      std::span<const std::string> scene_ids, Rng& rng) {
  const std::vector<std::string> mentioned = IdsIn(feedback);
  std::vector<std::string> pool(scene_ids.begin(), scene_ids.end());
  for (const auto& id : mentioned) {
    if (std::find(pool.begin(), pool.end(), id) == pool.end()) pool.push_back(id);
  }
  if (pool.size() < 2) {
    int max_id = -1;
    for (const auto& id : pool) max_id = std::max(max_id, IdNumber(id));
    pool.push_back(fmt::format("object_{}", max_id + 1));
  }
  std::map<std::string, std::string> mapping;
  for (const auto& id : mentioned) {
    const double u = rng.Uniform();
    // Uniform over the pool without `id`: draw an index among size-1 and skip id's slot.
    const auto self =
        static_cast<std::size_t>(std::find(pool.begin(), pool.end(), id) - pool.begin());
    std::size_t k = static_cast<std::size_t>(rng.UniformInt(pool.size() - 1));
    if (k >= self) ++k;
    if (u < rate) mapping[id] = pool[k];
  }
  return ReplaceIds(std::string(feedback), mapping);
}

// The line without its cause: everything after "Violation: [Tag]" becomes a placeholder.
std::optional<std::string> DropCause(const std::string& line) {
  static constexpr std::string_view kMarker = "Violation: ";
  const auto at = line.find(kMarker);
  if (at == std::string::npos) return std::nullopt;
  std::size_t keep = at + kMarker.size();
  if (keep < line.size() && line[keep] == '[') {
    const auto close = line.find(']', keep);
    if (close != std::string::npos) keep = close + 1;
  }
  std::string out = line.substr(0, keep);
  if (out.back() != ' ') out += ' ';
  return out + "(cause not reported)";
}

std::string Incomplete(std::string_view feedback, double rate, Rng& rng) {
  std::string out;
  std::size_t start = 0;
  while (start <= feedback.size()) {
    const std::size_t nl = feedback.find('\n', start);
    const std::size_t end = nl == std::string_view::npos ? feedback.size() : nl;
    std::string line(feedback.substr(start, end - start));
    const double u = rng.Uniform();
    const bool drop_ids_first = rng.Uniform() < 0.5;
    if (u < rate) {
      const bool has_ids = std::regex_search(line, IdPattern());
      auto cause_dropped = DropCause(line);
      auto drop_ids = [&] { return std::regex_replace(line, IdPattern(), "[unknown]"); };
      if (has_ids && (drop_ids_first || !cause_dropped)) {
        line = drop_ids();
      } else if (cause_dropped) {
        line = *cause_dropped;
      }
    }
    out += line;
    if (nl == std::string_view::npos) break;
    out += '\n';
    start = nl + 1;
  }
  return out;
}

}  // namespace

Result<FeedbackNoise> ParseFeedbackNoise(std::string_view text) {
  if (text == "none") return FeedbackNoise::kNone;
  if (text == "incorrect") return FeedbackNoise::kIncorrect;
  if (text == "incomplete") return FeedbackNoise::kIncomplete;
  return MakeError(ErrorCode::kInvalidArgument,
                   fmt::format("unknown feedback noise '{}' (none, incorrect, incomplete)", text));
}

std::string_view ToString(FeedbackNoise noise) {
  switch (noise) {
    case FeedbackNoise::kNone:
      return "none";
    case FeedbackNoise::kIncorrect:
      return "incorrect";
    case FeedbackNoise::kIncomplete:
      return "incomplete";
  }
  return "?";
}

std::string ApplyFeedbackNoise(std::string_view feedback, const FeedbackNoiseOptions& options,
                               std::span<const std::string> scene_ids, Rng& rng) {
  IFL_CHECK(options.rate >= 0.0 && options.rate <= 1.0, "rate must be in [0, 1], got {}",
            options.rate);
  switch (options.mode) {
    case FeedbackNoise::kNone:
      return std::string(feedback);
    case FeedbackNoise::kIncorrect:
      return Incorrect(feedback, options.rate, scene_ids, rng);
    case FeedbackNoise::kIncomplete:
      return Incomplete(feedback, options.rate, rng);
  }
  return std::string(feedback);
}

}  // namespace ifl::eval
