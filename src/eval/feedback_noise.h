// Feedback-layer noise for the robustness experiment (paper §4.3, Table 4), as transforms of
// the feedback text the twin produces, one violation per line, e.g.
//   "250 occurrences: Step 0, Action pick, Violation: [Twin] Collision detected between
//    object_5 object gripper finger"
// - incorrect: object ids are swapped for other ids of the scene (consistently within one
//   feedback text: every mention of object_5 becomes the same wrong id);
// - incomplete: a line loses either its object ids ("[unknown]") or its cause (the text after
//   the "[Source]" tag of the violation).
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/rng.h"

namespace ifl::eval {

enum class FeedbackNoise { kNone, kIncorrect, kIncomplete };

// "none", "incorrect", "incomplete".
Result<FeedbackNoise> ParseFeedbackNoise(std::string_view text);
std::string_view ToString(FeedbackNoise noise);

struct FeedbackNoiseOptions {
  FeedbackNoise mode = FeedbackNoise::kNone;
  // Probability that an id (incorrect) or a line (incomplete) is corrupted.
  double rate = 1.0;
};

// The transformed text. `scene_ids` are the object ids of the scene ("object_0", ...), the
// pool wrong ids are drawn from; ids in the text that are not in the pool join it. With fewer
// than two ids in total, "incorrect" invents object_<max+1> as the wrong id. Deterministic
// given the rng state; kNone returns the text unchanged.
std::string ApplyFeedbackNoise(std::string_view feedback, const FeedbackNoiseOptions& options,
                               std::span<const std::string> scene_ids, Rng& rng);

}  // namespace ifl::eval
