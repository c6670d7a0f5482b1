#include "ccsp/violation_mode.h"

#include <fmt/format.h>

#include <algorithm>
#include <tuple>

namespace ifl::ccsp {

std::string_view ToString(ModeKind kind) {
  switch (kind) {
    case ModeKind::kViolation:
      return "violation";
    case ModeKind::kProgramError:
      return "program_error";
    case ModeKind::kEmptyPlan:
      return "empty_plan";
  }
  return "unknown";
}

std::string ViolationModeText(int step, std::string_view action, std::string_view message) {
  return fmt::format("Step {}, Action {}, Violation: {}", step, action, message);
}

std::string ViolationMode::Text() const {
  switch (kind) {
    case ModeKind::kViolation:
      return ViolationModeText(step, action, message);
    case ModeKind::kProgramError:
      return "Program error: " + message;
    case ModeKind::kEmptyPlan:
      return "Program error: gen_plan returned an empty plan";
  }
  return message;
}

std::string ErrorSummaryLine(std::string_view text) {
  constexpr std::string_view kSpace = " \t\r\n";
  std::string_view rest = text;
  while (!rest.empty()) {
    const std::size_t nl = rest.find_last_of('\n');
    std::string_view line = nl == std::string_view::npos ? rest : rest.substr(nl + 1);
    const std::size_t b = line.find_first_not_of(kSpace);
    if (b != std::string_view::npos) {
      line = line.substr(b, line.find_last_not_of(kSpace) - b + 1);
      return std::string(line);
    }
    if (nl == std::string_view::npos) break;
    rest = rest.substr(0, nl);
  }
  return "(empty error message)";
}

bool RanksBefore(const ViolationMode& a, const ViolationMode& b) {
  if (a.count != b.count) return a.count > b.count;
  if (a.first_sample != b.first_sample) return a.first_sample < b.first_sample;
  return a.Text() < b.Text();
}

std::string FeedbackText(const std::vector<ViolationMode>& ranked, const FeedbackOptions& options) {
  const std::string_view word = options.protocol_spelling ? "occurences" : "occurrences";
  std::string out;
  const std::size_t n =
      std::min(ranked.size(), static_cast<std::size_t>(std::max(0, options.top_k)));
  for (std::size_t i = 0; i < n; ++i) {
    const ViolationMode& m = ranked[i];
    out += fmt::format("{} {}: {}\n", m.count, word, m.Text());
    if (options.include_tracebacks && m.kind == ModeKind::kProgramError && !m.detail.empty() &&
        m.detail != m.message) {
      out += fmt::format("First occurrence (sample {}):\n{}", m.first_sample, m.detail);
      if (!m.detail.ends_with('\n')) out += '\n';
    }
  }
  return out;
}

Json ToJson(const ViolationMode& mode) {
  Json j{{"kind", ToString(mode.kind)},
         {"text", mode.Text()},
         {"message", mode.message},
         {"count", mode.count},
         {"first_sample", mode.first_sample}};
  if (mode.kind == ModeKind::kViolation) {
    j["step"] = mode.step;
    j["action"] = mode.action;
  }
  if (mode.violation_kind) j["violation_kind"] = ToString(*mode.violation_kind);
  if (!mode.detail.empty()) j["detail"] = mode.detail;
  return j;
}

}  // namespace ifl::ccsp
