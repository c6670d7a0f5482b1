#include "graph/graph_dot.h"

#include <fmt/format.h>

#include <set>

namespace ifl::graph {
namespace {

std::string Quote(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c != '\r') {
      out += c;
    }
  }
  return out + "\"";
}

// Cuts at a UTF-8 character boundary.
std::string Shorten(std::string_view s, std::size_t max_chars) {
  std::size_t chars = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80 && chars++ == max_chars) {
      return std::string(s.substr(0, i)) + "...";
    }
  }
  return std::string(s);
}

}  // namespace

std::string ToDot(const InstructionGraph& graph, const DotOptions& options) {
  std::string out =
      "digraph instruction_graph {\n  rankdir=TB;\n  node [fontname=\"Helvetica\"];\n";
  std::set<std::string> sources;
  for (const Edge& e : graph.Edges()) {
    if (!graph.Find(e.from)) sources.insert(e.from);
  }
  for (const std::string& s : sources) {
    out += fmt::format("  {} [shape=note, label={}];\n", Quote(s), Quote(s));
  }
  for (const Node& n : graph.nodes()) {
    const std::string text = n.IsPlanning() ? n.subgoal : n.output;
    const std::string label =
        fmt::format("{}: {}\n{}", n.id, Info(n.type).title, Shorten(text, options.max_label_chars));
    out += fmt::format("  {} [{}, label={}];\n", Quote(n.id),
                       n.IsPlanning() ? "shape=box"
                                      : "shape=ellipse, style=filled, "
                                        "fillcolor=\"#fff2cc\"",
                       Quote(label));
  }
  for (const Edge& e : graph.Edges()) {
    out += fmt::format("  {} -> {}", Quote(e.from), Quote(e.to));
    if (!e.label.empty()) out += fmt::format(" [label={}]", Quote(e.label));
    out += ";\n";
  }
  if (options.plan_order_edges) {
    const auto plan = graph.PlanningNodes();
    for (std::size_t i = 1; i < plan.size(); ++i) {
      out += fmt::format("  {} -> {} [style=dotted, color=gray, constraint=false];\n",
                         Quote(plan[i - 1]->id), Quote(plan[i]->id));
    }
  }
  return out + "}\n";
}

}  // namespace ifl::graph
