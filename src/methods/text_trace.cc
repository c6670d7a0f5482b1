#include "methods/text_trace.h"

#include <fmt/core.h>

#include "core/terminal_text.h"
#include "graph/node_type.h"

namespace ifl::methods {

namespace {

// Everything the trace prints may hold model or program text: control characters are escaped.
template <typename... Args>
void Print(std::FILE* out, fmt::format_string<Args...> format, Args&&... args) {
  std::fputs(EscapeControl(fmt::format(format, std::forward<Args>(args)...)).c_str(), out);
}

std::string Clip(std::string_view s, std::size_t n) {
  std::string out(s.substr(0, n));
  for (char& c : out) {
    if (c == '\n') c = ' ';
  }
  if (s.size() > n) out += "...";
  return out;
}

std::string Indent(std::string_view text, std::string_view prefix) {
  std::string out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    out += fmt::format("{}{}\n", prefix, text.substr(pos, nl - pos));
    pos = nl + 1;
  }
  return out;
}

}  // namespace

void TextTrace::OnEpisodeStart(const EpisodeSpec& spec, std::string_view method) {
  Print(out_, "== {} on {} (seed {}), model {}\nGoal: {}\n", method, spec.instance->info().name,
        spec.seed, spec.llm_spec, spec.instance->info().goal);
}

void TextTrace::OnRoundStart(int round) {
  Print(out_, "\n-- Round {}{}\n", round, round == 0 ? " (construct)" : " (feedback)");
}

void TextTrace::OnGraph(int /*round*/, const graph::InstructionGraph& g,
                        const graph::GraphDiff* diff) {
  Print(out_, "Instruction graph ({} nodes):\n", g.size());
  for (const graph::Node& n : g.nodes()) {
    std::string inputs;
    for (const auto& i : n.inputs) inputs += (inputs.empty() ? "" : ", ") + i;
    const bool computed = n.extra.is_object() && n.extra.value("source", "") == "computed";
    Print(out_, "  {:<4} {:<32} <- [{}]{}\n       {}\n", n.id, graph::ToString(n.type), inputs,
          computed ? "  (computed from the state)" : "",
          Clip(n.IsPlanning() ? n.subgoal : n.output, 110));
  }
  if (diff != nullptr) Print(out_, "Graph diff:\n{}", Indent(diff->ToText(), "  "));
}

void TextTrace::OnProgram(int /*round*/, const agents::GeneratedProgram& p) {
  int lines = 0;
  for (char c : p.code) lines += c == '\n';
  Print(out_, "Program: {} lines", lines + 1);
  if (p.diff) {
    std::string asked, changed;
    for (int k : p.requested_blocks) asked += fmt::format("{}{}", asked.empty() ? "" : ",", k);
    for (int k : p.diff->blocks_changed)
      changed += fmt::format("{}{}", changed.empty() ? "" : ",", k);
    Print(out_, ", {} changed (+{} -{}); blocks asked [{}], blocks changed [{}]",
          p.diff->lines_changed(), p.diff->lines_added, p.diff->lines_removed, asked, changed);
  }
  Print(out_, "\n");
  for (const auto& w : p.warnings) Print(out_, "  warning: {}\n", w);
  last_quarter_ = -1;
  last_completed_ = -1;
}

void TextTrace::OnCcspProgress(const ccsp::CcspProgress& p) {
  if (p.budget <= 0) return;
  const double f = double(p.completed) / double(p.budget);
  if (bar_) {
    constexpr int kWidth = 30;
    const int filled = std::min(kWidth, int(f * kWidth + 0.5));
    fmt::print(out_, "\rCCSP [{}{}] {:>5}/{}{}", std::string(std::size_t(filled), '#'),
               std::string(std::size_t(kWidth - filled), '.'), p.completed, p.budget,
               p.feasible_found ? " feasible found" : "");
    if (p.finished) std::fputc('\n', out_);
    std::fflush(out_);
    return;
  }
  const int quarter = p.finished ? 4 : int(f * 4);
  if (quarter == last_quarter_ || p.completed == last_completed_) return;
  last_quarter_ = quarter;
  last_completed_ = p.completed;
  Print(out_, "CCSP {}/{}{}\n", p.completed, p.budget, p.feasible_found ? " (feasible)" : "");
}

void TextTrace::OnCheck(int /*round*/, const PlanCheck& c) {
  if (c.ccsp) {
    Print(out_, "CCSP: {} after {} samples ({:.1f} s)\n",
          c.ccsp->feasible ? "feasible" : "no feasible plan", c.ccsp->samples_used, c.ccsp_seconds);
  }
  if (c.goal) {
    Print(out_, "Executed {} actions; goal {}{}: {}\n", c.executed_plan.size(),
          c.goal->judged_by == "none" ? "not judged"
          : c.goal->met               ? "met"
                                      : "not met",
          c.goal->judged_by == "check" ? "" : fmt::format(" (judged by {})", c.goal->judged_by),
          c.goal->reason);
  }
  Print(out_, "Check: {}\n", ToString(c.outcome));
  if (!c.feedback.empty()) Print(out_, "Feedback:\n{}", Indent(c.feedback, "  "));
}

void TextTrace::OnConstraint(int /*round*/, const agents::InducedConstraint& c) {
  Print(out_, "Constraint: {}\n", c.printed);
  if (!c.reply.explanation.empty()) {
    Print(out_, "Diagnosis: {}\n", Clip(c.reply.explanation, 400));
  }
}

void TextTrace::OnNote(std::string_view text) { Print(out_, "{}\n", text); }

void TextTrace::OnResult(const EpisodeOutcome& o) {
  Print(out_, "\n== Result: {} ({}) after {} feedback round{}: {}\n",
        o.success ? "SUCCESS" : "FAILURE", o.status, o.feedback_rounds,
        o.feedback_rounds == 1 ? "" : "s", o.reason);
}

}  // namespace ifl::methods
