#include "report/episode_html.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "report/graph_svg.h"
#include "report/html_text.h"
#include "report/svg_charts.h"

namespace ifl::report {

namespace {

// Field access that never throws: records are files, and a page must come out of any of them.
const Json* Get(const Json& j, std::string_view key) {
  if (!j.is_object()) return nullptr;
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return nullptr;
  return &*it;
}

const Json* Get(const Json* j, std::string_view key) { return j ? Get(*j, key) : nullptr; }

std::string Text(const Json* j, std::string_view fallback = "") {
  if (j == nullptr) return std::string(fallback);
  if (j->is_string()) return j->get<std::string>();
  return j->dump();
}

double Number(const Json* j, double fallback = 0) {
  return j != nullptr && j->is_number() ? j->get<double>() : fallback;
}

bool Flag(const Json* j) { return j != nullptr && j->is_boolean() && j->get<bool>(); }

const Json& Array(const Json* j) {
  static const Json empty = Json::array();
  return j != nullptr && j->is_array() ? *j : empty;
}

std::string Esc(std::string_view s) { return HtmlEscape(s); }

std::string Seconds(double s) {
  return s >= 10 ? fmt::format("{:.1f} s", s) : fmt::format("{:.3g} s", s);
}

std::string JoinValues(const Json& a) {
  std::string out;
  for (const Json& v : a) out += (out.empty() ? "" : ", ") + Text(&v);
  return out;
}

std::string ActionText(const Json& a) {
  if (!a.is_object()) return a.dump();
  std::string params;
  for (const Json& p : Array(Get(a, "params"))) {
    if (!params.empty()) params += ", ";
    params += p.is_number() ? ShortNumber(p.get<double>(), 4) : p.dump();
  }
  return fmt::format("{}([{}])", Text(Get(a, "name"), "?"), params);
}

std::string Badge(const std::string& outcome) {
  const char* cls = outcome == "success" ? "ok"
                    : outcome == "goal_not_met" || outcome == "infeasible" ||
                            outcome == "program_error" || outcome == "failure" ||
                            outcome == "error" || outcome == "agent_error" || outcome == "llm_error"
                        ? "bad"
                        : "other";
  return fmt::format("<span class=\"badge {}\">{}</span>", cls, Esc(outcome));
}

std::string Pictures(const std::vector<ReportImage>& images) {
  if (images.empty()) return {};
  std::string out = "<div class=\"pictures\">\n";
  for (const ReportImage& im : images) {
    out += fmt::format(
        "<figure><img alt=\"{0}\" src=\"data:image/png;base64,{1}\"><figcaption>{0}"
        "</figcaption></figure>\n",
        Esc(im.caption), im.png_base64);
  }
  return out + "</div>\n";
}

std::string Header(const Json& record) {
  const Json* result = Get(record, "result");
  const bool success = Flag(Get(result, "success"));
  std::string out = fmt::format(
      "<header>\n<h1>{} on <code>{}</code>, seed {}</h1>\n<p>{} &middot; {} feedback round{} "
      "&middot; {}</p>\n<p class=\"goal\"><b>Goal:</b> {}</p>\n",
      Esc(Text(Get(record, "method"), "?")), Esc(Text(Get(record, "task"), "?")),
      Esc(Text(Get(record, "seed"), "?")),
      success ? "<span class=\"badge ok\">goal met</span>"
              : fmt::format("<span class=\"badge bad\">{}</span>",
                            Esc(Text(Get(result, "status"), "not finished"))),
      Esc(Text(Get(result, "feedback_rounds"), "?")),
      Number(Get(result, "feedback_rounds")) == 1 ? "" : "s", Esc(Text(Get(result, "reason"), "")),
      Esc(Text(Get(record, "goal"))));
  out += "<table class=\"facts\">\n";
  const auto row = [&](const char* name, const std::string& value) {
    if (!value.empty()) out += fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", name, Esc(value));
  };
  row("domain", Text(Get(record, "domain")));
  row("model",
      fmt::format("{} ({})", Text(Get(record, "model"), "?"), Text(Get(record, "llm"), "?")));
  if (const Json* o = Get(record, "options"); o && o->is_object()) {
    std::string opts;
    for (const auto& [k, v] : o->items())
      opts += fmt::format("{}{}={}", opts.empty() ? "" : ", ", k, Text(&v));
    row("options", opts);
  }
  if (const Json* t = Get(Get(record, "timings"), "total_seconds")) {
    row("wall time", Seconds(Number(t)));
  }
  if (const Json* total = Get(Get(record, "tokens"), "total")) {
    row("model calls", fmt::format("{} ({} answered from the cache or a recording), {} prompt + {} "
                                   "completion tokens",
                                   Text(Get(total, "calls"), "0"), Text(Get(total, "cached"), "0"),
                                   Text(Get(total, "prompt_tokens"), "0"),
                                   Text(Get(total, "completion_tokens"), "0")));
  }
  out += "</table>\n<nav><b>Jump to:</b> <a href=\"#scene\">scene</a>";
  for (const Json& r : Array(Get(record, "rounds"))) {
    const std::string k = Text(Get(r, "round"), "?");
    out += fmt::format("<a href=\"#round-{0}\">round {0}</a>", Esc(k));
  }
  return out + "<a href=\"#verdict\">verdict</a></nav>\n</header>\n";
}

std::string SceneSection(const Json& record, const EpisodeImages& images) {
  std::string out = "<section id=\"scene\">\n<h2>The scene</h2>\n";
  if (images.scene.empty()) {
    out += fmt::format("<p class=\"note\">{}</p>\n",
                       Esc(images.note.empty() ? "No pictures of this scene." : images.note));
  } else {
    out += Pictures(images.scene);
  }
  if (const Json* s = Get(record, "initial_state")) {
    out += fmt::format(
        "<details><summary>The state text every agent read</summary><pre>{}</pre></details>\n",
        Esc(Text(s)));
  }
  return out + "</section>\n";
}

std::string GraphPart(const Json& round) {
  const Json* graph = Get(round, "graph");
  if (graph == nullptr) {
    return "<h3>Instruction graph</h3>\n<p class=\"note\">This method has no planner, so there "
           "is no instruction graph.</p>\n";
  }
  std::string out = "<h3>Instruction graph</h3>\n";
  const Json* diff = Get(*graph, "diff");
  std::vector<std::string> added, changed, removed;
  for (const Json& n : Array(Get(diff, "added"))) added.push_back(Text(Get(n, "id")));
  for (const Json& c : Array(Get(diff, "changed"))) changed.push_back(Text(Get(c, "after")));
  for (const Json& n : Array(Get(diff, "removed"))) {
    removed.push_back(fmt::format("{} ({})", Text(Get(n, "id")), Text(Get(n, "type"))));
  }
  const std::string dot = Text(Get(*graph, "dot"));
  if (dot.empty()) {
    out += "<p class=\"note\">The record has no DOT export of this graph.</p>\n";
  } else if (auto svg = DotToSvg(MarkNodes(dot, added, changed))) {
    out += fmt::format("<div class=\"graph\">\n{}</div>\n", *svg);
  } else {
    out += fmt::format("<p class=\"note\">{}; the DOT text:</p><pre>{}</pre>\n",
                       Esc(svg.error().ToString()), Esc(dot));
  }
  out +=
      "<p class=\"legend\">Boxes: planning nodes (subgoals, in plan order along the dotted "
      "edges). Yellow ellipses: reasoning nodes. Notes: the inputs (goal, initial state, "
      "symbolic constraint).";
  if (diff != nullptr) {
    out +=
        " <span style=\"color:#2ca02c\">Green outline</span>: added this round; "
        "<span style=\"color:#ff7f0e\">orange</span>: changed.";
  }
  out += "</p>\n";
  if (diff != nullptr) {
    out += "<ul class=\"graph-diff\">\n";
    out += fmt::format("<li>added: {}</li>\n",
                       added.empty() ? "none" : Esc(fmt::format("{}", fmt::join(added, ", "))));
    out += fmt::format("<li>changed: {}</li>\n",
                       changed.empty() ? "none" : Esc(fmt::format("{}", fmt::join(changed, ", "))));
    out += fmt::format("<li>removed: {}</li>\n",
                       removed.empty() ? "none" : Esc(fmt::format("{}", fmt::join(removed, ", "))));
    if (Flag(Get(diff, "plan_order_changed"))) out += "<li>the plan order changed</li>\n";
    if (const Json* r = Get(diff, "rewritten_subgoals"); r && !r->empty()) {
      out += fmt::format("<li>subgoals to rewrite: {}</li>\n", Esc(JoinValues(*r)));
    }
    out += "</ul>\n";
  }
  const Json& subgoals = Array(Get(*graph, "subgoals"));
  if (!subgoals.empty()) {
    out += "<details open><summary>Subgoals (plan order)</summary><ol>\n";
    for (const Json& s : subgoals) {
      out += fmt::format("<li>{} <span class=\"note\">({})</span></li>\n",
                         Esc(Text(Get(s, "text"))), Esc(Text(Get(s, "node"))));
    }
    out += "</ol></details>\n";
  }
  for (const Json& w : Array(Get(*graph, "warnings"))) {
    out += fmt::format("<p class=\"note\">graph warning: {}</p>\n", Esc(Text(&w)));
  }
  return out;
}

std::string DiffBlock(const std::string& unified) {
  std::string out = "<pre class=\"diff\">";
  std::size_t start = 0;
  while (start < unified.size()) {
    std::size_t end = unified.find('\n', start);
    if (end == std::string::npos) end = unified.size();
    const std::string_view line(unified.data() + start, end - start);
    const char* cls = line.starts_with("+") ? "add" : line.starts_with("-") ? "del" : "ctx";
    out += fmt::format("<span class=\"{}\">{}</span>", cls, Esc(line.empty() ? " " : line));
    start = end + 1;
  }
  return out + "</pre>\n";
}

std::string ProgramPart(const Json& round) {
  const Json* program = Get(round, "program");
  if (program == nullptr) return "<h3>Program</h3>\n<p class=\"note\">No program this round.</p>\n";
  std::string out = "<h3>Program</h3>\n";
  const std::string code = Text(Get(*program, "code"));
  if (const Json* diff = Get(*program, "diff")) {
    out += fmt::format(
        "<p>Against the previous round: <b>{}</b> line{} added, <b>{}</b> removed "
        "(<b>{}</b> changed).",
        Text(Get(*diff, "lines_added"), "0"), Number(Get(*diff, "lines_added")) == 1 ? "" : "s",
        Text(Get(*diff, "lines_removed"), "0"), Text(Get(*diff, "lines_changed"), "0"));
    if (const Json* b = Get(*diff, "blocks_changed"); b && !b->empty()) {
      out += fmt::format(" Subgoal blocks touched: {}.", Esc(JoinValues(*b)));
    }
    if (const Json* b = Get(*program, "requested_blocks"); b && !b->empty()) {
      out += fmt::format(" Asked to change: {}.", Esc(JoinValues(*b)));
    }
    if (const Json* b = Get(*program, "unrequested_changes"); b && !b->empty()) {
      out += fmt::format(" Changed without being asked: {}.", Esc(JoinValues(*b)));
    }
    out += "</p>\n";
    out += DiffBlock(Text(Get(*diff, "unified")));
    out += fmt::format("<details><summary>The whole program</summary><pre>{}</pre></details>\n",
                       Esc(code));
  } else if (!code.empty()) {
    out += fmt::format("<pre class=\"code\">{}</pre>\n", Esc(code));
  }
  for (const Json& w : Array(Get(*program, "warnings"))) {
    out += fmt::format("<p class=\"note\">program warning: {}</p>\n", Esc(Text(&w)));
  }
  if (const Json* plan = Get(*program, "plan"); plan && plan->is_array()) {
    out += "<p>The plan it gives:</p><ol>\n";
    for (const Json& a : *plan)
      out += fmt::format("<li><code>{}</code></li>\n", Esc(ActionText(a)));
    out += "</ol>\n";
  }
  return out;
}

std::vector<ParameterRange> Ranges(const Json& statistics) {
  std::vector<ParameterRange> out;
  const auto spread = [](const Json* side) -> std::optional<Spread> {
    const Json* n = Get(side, "numeric");
    if (n == nullptr || Number(Get(*n, "count")) <= 0) return std::nullopt;
    return Spread{Number(Get(*n, "min")), Number(Get(*n, "q25")), Number(Get(*n, "q50")),
                  Number(Get(*n, "q75")), Number(Get(*n, "max")), long(Number(Get(*n, "count")))};
  };
  for (const Json& p : Array(Get(statistics, "parameters"))) {
    ParameterRange r{Text(Get(p, "name"), "?"), spread(Get(p, "failing")),
                     spread(Get(p, "passing"))};
    if (r.failing || r.passing) out.push_back(std::move(r));
  }
  return out;
}

std::string CcspPart(const Json& check) {
  std::string out = "<h3>Sampling (CCSP)</h3>\n";
  const Json* ccsp = Get(check, "ccsp");
  if (const Json* twin = Get(check, "twin_check")) {
    out += fmt::format("<p>One simulation of the grounded plan: {}{}.</p>\n",
                       Flag(Get(*twin, "feasible")) ? "feasible" : "infeasible",
                       Get(*twin, "failing_step")
                           ? fmt::format(", failing at step {}", Text(Get(*twin, "failing_step")))
                           : "");
  }
  if (ccsp == nullptr) {
    out += "<p class=\"note\">No CCSP run this round.</p>\n";
    return out;
  }
  const Json* stats = Get(*ccsp, "statistics");
  out += fmt::format(
      "<p>{} &middot; {} of a budget of {} samples used ({} strategy) &middot; {} violating, "
      "{} program errors{} &middot; {}.</p>\n",
      Flag(Get(*ccsp, "feasible"))
          ? fmt::format("<span class=\"badge ok\">feasible</span> (sample {})",
                        Esc(Text(Get(*ccsp, "solution_index"), "?")))
          : std::string("<span class=\"badge bad\">no feasible plan</span>"),
      Esc(Text(Get(*ccsp, "samples_used"), "?")), Esc(Text(Get(*ccsp, "budget"), "?")),
      Esc(Text(Get(*ccsp, "strategy"), "rejection")), Esc(Text(Get(stats, "violating"), "0")),
      Esc(Text(Get(stats, "program_errors"), "0")),
      Number(Get(stats, "empty_plans")) > 0
          ? fmt::format(", {} empty plans", Text(Get(stats, "empty_plans")))
          : "",
      Seconds(Number(Get(Get(*ccsp, "timing"), "total_seconds"))));
  std::vector<Bar> bars;
  for (const Json& m : Array(Get(*ccsp, "modes"))) {
    if (bars.size() == 10) break;
    bars.push_back({Text(Get(m, "text"), Text(Get(m, "message"))), Number(Get(m, "count"))});
  }
  if (!bars.empty()) {
    out += "<p>Violation modes (samples failing this way):</p>\n<div class=\"chart\">\n" +
           BarChart(bars) + "</div>\n";
  }
  if (stats != nullptr) {
    const std::vector<ParameterRange> ranges = Ranges(*stats);
    if (!ranges.empty()) {
      out +=
          "<p>Where the failing and passing samples of each parameter lay (line: min to max; "
          "box: middle half; tick: median):</p>\n<div class=\"chart\">\n" +
          RangeChart(ranges) + "</div>\n";
    }
  }
  if (const Json* f = Get(check, "feedback"); f && !Text(f).empty()) {
    out += fmt::format(
        "<details><summary>The feedback text of the check</summary><pre>{}</pre>"
        "</details>\n",
        Esc(Text(f)));
  }
  return out;
}

std::string ExecutionPart(const Json& check, const std::vector<ReportImage>* after) {
  std::string out = "<h3>Execution and goal check</h3>\n";
  if (const Json* pe = Get(check, "program_error")) {
    out += fmt::format("<p><span class=\"badge bad\">program error</span> {}: {}{}</p>\n",
                       Esc(Text(Get(*pe, "kind"))), Esc(Text(Get(*pe, "message"))),
                       Get(*pe, "line") ? fmt::format(" (line {})", Text(Get(*pe, "line"))) : "");
    if (const Json* tb = Get(*pe, "traceback"))
      out += fmt::format("<pre>{}</pre>\n", Esc(Text(tb)));
  }
  const Json* exec = Get(check, "execution");
  if (exec == nullptr) {
    out += "<p class=\"note\">Nothing was executed this round.</p>\n";
  } else {
    const Json& plan = Array(Get(*exec, "plan"));
    const Json& steps = Array(Get(*exec, "step_violations"));
    out += fmt::format(
        "<details{}><summary>The executed plan: {} action{}{}</summary>\n"
        "<table><tr><th>step</th><th>action</th><th>violations</th></tr>\n",
        plan.size() <= 12 ? " open" : "", plan.size(), plan.size() == 1 ? "" : "s",
        Flag(Get(*exec, "truncated")) ? " (truncated to the step budget)" : "");
    for (std::size_t i = 0; i < plan.size(); ++i) {
      std::string v;
      if (i < steps.size()) {
        for (const Json& x : Array(&steps[i])) {
          v += (v.empty() ? "" : "<br>") + Esc(Text(Get(x, "message"), x.dump()));
        }
      }
      out += fmt::format("<tr><td>{}</td><td><code>{}</code></td><td>{}</td></tr>\n", i,
                         Esc(ActionText(plan[i])), v.empty() ? "none" : v);
    }
    out += "</table></details>\n";
  }
  if (const Json* goal = Get(check, "goal")) {
    const std::string by = Text(Get(*goal, "judged_by"), "check");
    out += fmt::format(
        "<p class=\"goal-check\">Goal {} <span class=\"note\">(judged by {})</span>: "
        "{}</p>\n",
        by == "none"              ? "<span class=\"badge other\">not judged</span>"
        : Flag(Get(*goal, "met")) ? "<span class=\"badge ok\">met</span>"
                                  : "<span class=\"badge bad\">not met</span>",
        Esc(by), Esc(Text(Get(*goal, "reason"))));
    if (const Json* e = Get(*goal, "judge_error")) {
      out += fmt::format("<p class=\"note\">judge error: {}</p>\n", Esc(Text(e)));
    }
    // --goal-check vlm|both: the programmatic and the VLM verdict side by side.
    const Json* details = Get(*goal, "details");
    if (const Json* verdicts = details != nullptr ? Get(*details, "verdicts") : nullptr) {
      out += "<table class=\"verdicts\"><tr><th>check</th><th>verdict</th><th>reason</th></tr>\n";
      for (const char* who : {"programmatic", "vlm"}) {
        const Json* v = Get(*verdicts, who);
        if (v == nullptr) continue;
        out += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                           std::string_view(who) == "vlm" ? "VLM (renders)" : "programmatic",
                           Flag(Get(*v, "met")) ? "met" : "not met", Esc(Text(Get(*v, "reason"))));
      }
      out += "</table>\n";
      if (const Json* agree = Get(*verdicts, "agree")) {
        out += fmt::format("<p class=\"note\">The VLM {} the programmatic check.</p>\n",
                           Flag(agree) ? "agrees with" : "disagrees with");
      }
    }
  }
  if (after != nullptr && !after->empty()) {
    out += "<p>After execution:</p>\n" + Pictures(*after);
  }
  return out;
}

std::string ConstraintPart(const Json& round) {
  const Json* diagnostics = Get(round, "diagnostics");
  const Json* constraint = Get(round, "constraint");
  if (diagnostics == nullptr && constraint == nullptr) return {};
  std::string out = "<h3>Diagnosis and constraint</h3>\n";
  if (diagnostics != nullptr) {
    out += fmt::format(
        "<details><summary>The computed diagnostics given to the constraint "
        "generator</summary><pre>{}</pre></details>\n",
        Esc(Text(diagnostics)));
  }
  if (constraint != nullptr) {
    if (const Json* d = Get(*constraint, "diagnosis")) {
      out += fmt::format("<p><b>Diagnosis:</b> {}</p>\n", Esc(Text(d)));
    }
    out +=
        fmt::format("<p><b>Constraint:</b></p><pre class=\"constraint\">{}</pre>\n",
                    Esc(Text(Get(*constraint, "printed"), Text(Get(*constraint, "as_written")))));
    const Json& atoms = Array(Get(*constraint, "atoms"));
    if (!atoms.empty()) {
      out +=
          "<details><summary>Its atoms</summary><table><tr><th>atom</th><th>category</th>"
          "</tr>\n";
      for (const Json& a : atoms) {
        out += fmt::format("<tr><td><code>{}</code></td><td>{}</td></tr>\n",
                           Esc(Text(Get(a, "atom"))), Esc(Text(Get(a, "category"))));
      }
      out += "</table></details>\n";
    }
    const Json& evidence = Array(Get(*constraint, "evidence"));
    if (!evidence.empty()) {
      out += "<details><summary>Evidence of the samples for each part</summary><ul>\n";
      for (const Json& e : evidence) {
        out +=
            fmt::format("<li>{}{}</li>\n", Esc(Text(Get(e, "summary"), Text(Get(e, "constraint")))),
                        Flag(Get(e, "contradicted")) ? " <b>(contradicted)</b>" : "");
      }
      out += "</ul></details>\n";
    }
  }
  return out;
}

std::string CallsPart(const Json& record, const Json& round, int k) {
  std::string out = "<h3>Timings and model calls</h3>\n";
  if (const Json* t = Get(round, "timings"); t && t->is_object() && !t->empty()) {
    out += "<table><tr>";
    for (const auto& [name, v] : t->items()) out += fmt::format("<th>{}</th>", Esc(name));
    out += "</tr><tr>";
    for (const auto& [name, v] : t->items()) out += fmt::format("<td>{}</td>", Seconds(Number(&v)));
    out += "</tr></table>\n";
  }
  std::string rows;
  int calls = 0;
  for (const Json& e : Array(Get(record, "exchanges"))) {
    if (int(Number(Get(e, "round"), -1)) != k) continue;
    ++calls;
    std::string chat;
    for (const Json& m : Array(Get(e, "messages"))) {
      chat += fmt::format("<p><b>{}</b></p><pre>{}</pre>\n", Esc(Text(Get(m, "role"))),
                          Esc(Text(Get(m, "content"))));
    }
    chat += fmt::format("<p><b>reply</b></p><pre>{}</pre>\n", Esc(Text(Get(e, "reply"))));
    rows += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td><details>"
        "<summary>show</summary>{}</details></td></tr>\n",
        Esc(Text(Get(e, "role"))), Esc(Text(Get(e, "purpose"))), Esc(Text(Get(e, "attempt"), "1")),
        Seconds(Number(Get(e, "latency_ms")) / 1000), Flag(Get(e, "cached")) ? "yes" : "no",
        Esc(Text(Get(e, "error"), "")), chat);
  }
  if (calls == 0) {
    out += "<p class=\"note\">No model calls this round.</p>\n";
  } else {
    out += fmt::format(
        "<table class=\"calls\"><tr><th>role</th><th>purpose</th><th>attempt</th><th>latency</th>"
        "<th>cached</th><th>reply not used because</th><th>messages</th></tr>\n{}</table>\n",
        rows);
  }
  return out;
}

std::string RoundSection(const Json& record, const Json& round, std::size_t index,
                         const EpisodeImages& images) {
  const int k = int(Number(Get(round, "round"), double(index)));
  const Json* check = Get(round, "check");
  const std::string outcome =
      Get(round, "error") ? "error" : Text(Get(check, "outcome"), "not checked");
  std::string out = fmt::format(
      "<section class=\"round\" id=\"round-{0}\" data-round=\"{0}\">\n<h2>Round {0}: {1} "
      "{2}</h2>\n",
      k, k == 0 ? "construct" : fmt::format("feedback round {}", k), Badge(outcome));
  if (const Json* e = Get(round, "error")) {
    out += fmt::format("<p><span class=\"badge bad\">stopped</span> {}</p>\n", Esc(Text(e)));
  }
  out += GraphPart(round);
  out += ProgramPart(round);
  if (check != nullptr) {
    out += CcspPart(*check);
    const auto it = images.after.find(k);
    out += ExecutionPart(*check, it == images.after.end() ? nullptr : &it->second);
  }
  out += ConstraintPart(round);
  out += CallsPart(record, round, k);
  return out + "</section>\n";
}

std::string VerdictSection(const Json& record) {
  const Json* result = Get(record, "result");
  const bool success = Flag(Get(result, "success"));
  const std::string status = Text(Get(result, "status"), "not finished");
  const double rounds = Number(Get(result, "feedback_rounds"));
  return fmt::format(
      "<section id=\"verdict\" class=\"verdict {}\">\n<h2>Verdict</h2>\n<p class=\"verdict-line\">"
      "{} after {} feedback round{}</p>\n<p>{}</p>\n</section>\n",
      success ? "success" : "failure",
      success ? "Goal met" : fmt::format("Not solved ({})", Esc(status)), ShortNumber(rounds),
      rounds == 1 ? "" : "s", Esc(Text(Get(result, "reason"))));
}

}  // namespace

Status CheckEpisodeRecord(const Json& record) {
  if (!record.is_object() || Text(Get(record, "schema")).rfind("instructflow.episode/", 0) != 0) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "not an episode record (no \"schema\": \"instructflow.episode/1\")");
  }
  if (Get(record, "rounds") == nullptr || !record["rounds"].is_array()) {
    return MakeError(ErrorCode::kInvalidArgument, "the episode record has no \"rounds\" array");
  }
  return {};
}

Result<std::string> EpisodeHtml(const Json& record, const EpisodeImages& images) {
  IFL_TRY(CheckEpisodeRecord(record));
  const bool success = Flag(Get(Get(record, "result"), "success"));
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>{} on {} seed {}: {}</title>\n<style>{}</style>\n</head>\n<body>\n",
      Esc(Text(Get(record, "method"), "?")), Esc(Text(Get(record, "task"), "?")),
      Esc(Text(Get(record, "seed"), "?")), success ? "goal met" : "not solved", kReportStyle);
  html += Header(record);
  html += SceneSection(record, images);
  const Json& rounds = record["rounds"];
  for (std::size_t i = 0; i < rounds.size(); ++i) {
    html += RoundSection(record, rounds[i], i, images);
  }
  html += VerdictSection(record);
  html +=
      "<p class=\"note\">Written by <code>instructflow report episode</code> from the episode "
      "record (docs/episode-record.md).</p>\n</body>\n</html>\n";
  return html;
}

}  // namespace ifl::report
