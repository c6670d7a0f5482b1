#include "graph/graph_diff.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

namespace ifl::graph {
namespace {

bool SameContent(const Node& a, const Node& b) {
  return a.type == b.type && a.output == b.output && a.subgoal == b.subgoal &&
         a.payload == b.payload;
}

std::vector<std::string> ChangedFields(const Node& a, const Node& b) {
  std::vector<std::string> fields;
  if (a.id != b.id) fields.push_back("id");
  if (a.inputs != b.inputs) fields.push_back("inputs");
  if (a.output != b.output && !(a.IsPlanning() && a.output == a.subgoal && b.output == b.subgoal)) {
    fields.push_back("output");
  }
  if (a.subgoal != b.subgoal) fields.push_back("subgoal");
  if (a.payload != b.payload) fields.push_back("payload");
  if (a.extra != b.extra) fields.push_back("extra");
  return fields;
}

std::string Short(std::string_view s, std::size_t max_chars = 80) {
  std::size_t chars = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80 && chars++ == max_chars) {
      return std::string(s.substr(0, i)) + "...";
    }
  }
  return std::string(s);
}

std::string Text(const Node& n) { return Short(n.IsPlanning() ? n.subgoal : n.output); }

std::string List(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i > 0 ? ", " : "") + items[i];
  return out + "]";
}

}  // namespace

GraphDiff Diff(const InstructionGraph& before, const InstructionGraph& after) {
  GraphDiff diff;
  const auto& old_nodes = before.nodes();
  const auto& new_nodes = after.nodes();
  std::vector<std::optional<std::size_t>> match(new_nodes.size());  // new -> old
  std::vector<bool> old_used(old_nodes.size(), false);

  // 1. same id and same content; 2. same content (renumbered); 3. same id and type.
  auto pass = [&](auto&& accept) {
    for (std::size_t j = 0; j < new_nodes.size(); ++j) {
      if (match[j]) continue;
      for (std::size_t i = 0; i < old_nodes.size(); ++i) {
        if (!old_used[i] && accept(old_nodes[i], new_nodes[j])) {
          match[j] = i;
          old_used[i] = true;
          break;
        }
      }
    }
  };
  pass([](const Node& a, const Node& b) { return a.id == b.id && SameContent(a, b); });
  pass([](const Node& a, const Node& b) { return SameContent(a, b); });
  pass([](const Node& a, const Node& b) { return a.id == b.id && a.type == b.type; });

  for (std::size_t j = 0; j < new_nodes.size(); ++j) {
    if (!match[j]) {
      diff.added.push_back(new_nodes[j]);
      continue;
    }
    const Node& old_node = old_nodes[*match[j]];
    std::vector<std::string> fields = ChangedFields(old_node, new_nodes[j]);
    if (!fields.empty()) diff.changed.push_back({old_node, new_nodes[j], std::move(fields)});
  }
  for (std::size_t i = 0; i < old_nodes.size(); ++i) {
    if (!old_used[i]) diff.removed.push_back(old_nodes[i]);
  }

  for (const Node* n : before.PlanningNodes()) diff.plan_before.push_back(n->id);
  int k = 0;
  std::vector<std::string> old_order_of_new;  // the old ids of the new plan, for comparison
  for (std::size_t j = 0; j < new_nodes.size(); ++j) {
    if (!new_nodes[j].IsPlanning()) continue;
    ++k;
    diff.plan_after.push_back(new_nodes[j].id);
    if (!match[j] || old_nodes[*match[j]].subgoal != new_nodes[j].subgoal) {
      diff.rewritten_subgoals.push_back(k);
    }
    old_order_of_new.push_back(match[j] ? old_nodes[*match[j]].id : "+" + new_nodes[j].id);
  }
  diff.plan_order_changed = old_order_of_new != diff.plan_before;
  return diff;
}

std::string GraphDiff::ToText() const {
  if (empty() && !plan_order_changed) return "no changes\n";
  std::string out;
  for (const Node& n : added) {
    out += fmt::format("+ {} {}: {}\n", n.id, ToString(n.type), Text(n));
  }
  for (const NodeChange& c : changed) {
    std::string id = c.after.id;
    if (c.before.id != c.after.id) id += fmt::format(" (was {})", c.before.id);
    std::string details;
    for (const std::string& f : c.fields) {
      if (!details.empty()) details += "; ";
      if (f == "inputs") {
        details += fmt::format("inputs {} -> {}", List(c.before.inputs), List(c.after.inputs));
      } else if (f == "subgoal") {
        details += fmt::format("subgoal \"{}\" -> \"{}\"", Short(c.before.subgoal),
                               Short(c.after.subgoal));
      } else if (f == "output") {
        details +=
            fmt::format("output \"{}\" -> \"{}\"", Short(c.before.output), Short(c.after.output));
      } else if (f != "id") {
        details += f + " changed";
      }
    }
    if (details.empty()) details = "renumbered";
    out += fmt::format("~ {} {}: {}\n", id, ToString(c.after.type), details);
  }
  for (const Node& n : removed) {
    out += fmt::format("- {} {}: {}\n", n.id, ToString(n.type), Text(n));
  }
  if (plan_order_changed) {
    out += fmt::format("plan order: {} -> {}\n", List(plan_before), List(plan_after));
  }
  return out;
}

}  // namespace ifl::graph
