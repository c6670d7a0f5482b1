// Failure modes of CCSP samples and the feedback text built from them. A mode is the
// protocol's key, "Step i, Action name, Violation: msg" (keyed by step index, §1.5), or a
// program error (a gen_plan exception, kept as a mode instead of aborting, §7 item 5).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/violation.h"

namespace ifl::ccsp {

enum class ModeKind {
  kViolation,     // a twin check failed at `step`
  kProgramError,  // gen_plan raised, timed out or returned a bad value
  kEmptyPlan,     // gen_plan returned no actions (PRoC3S took this as success, §7 item 5)
};

std::string_view ToString(ModeKind kind);

struct ViolationMode {
  ModeKind kind = ModeKind::kViolation;
  int step = -1;        // kViolation only
  std::string action;   // kViolation only
  std::string message;  // the violation text, or the error's summary (last) line
  std::optional<ViolationKind> violation_kind;
  std::int64_t count = 0;          // number of counted samples that showed this mode
  std::int64_t first_sample = -1;  // lowest sample index showing it
  std::string detail;              // kProgramError: the full error text (traceback) of first_sample

  // "Step 0, Action pick, Violation: [Twin] ...", "Program error: ZeroDivisionError: ...",
  // "Program error: gen_plan returned an empty plan".
  std::string Text() const;
};

// The protocol's mode key for a violation.
std::string ViolationModeText(int step, std::string_view action, std::string_view message);

// The last non-empty line of an error text, trimmed (for a Python traceback, the
// "ExceptionType: message" line).
std::string ErrorSummaryLine(std::string_view text);

// Ranking: count descending, then lowest first_sample, then Text(); a strict total order.
bool RanksBefore(const ViolationMode& a, const ViolationMode& b);

struct FeedbackOptions {
  int top_k = 2;
  // The protocol writes "occurences" (sic, §1.6); the paper and this project "occurrences".
  bool protocol_spelling = false;
  // Append the first traceback below a program-error line.
  bool include_tracebacks = true;
};

// One line per top-k mode of `ranked` (already ranked): "{count} occurrences: {Text()}\n";
// a program-error line is followed by its traceback. Empty when there is no mode.
std::string FeedbackText(const std::vector<ViolationMode>& ranked, const FeedbackOptions& options);

Json ToJson(const ViolationMode& mode);

}  // namespace ifl::ccsp
