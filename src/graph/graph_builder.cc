#include "graph/graph_builder.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>

namespace ifl::graph {
namespace {

std::string Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())) != 0) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())) != 0) s.remove_suffix(1);
  return std::string(s);
}

bool IsIdentifier(std::string_view s) {
  if (s.empty() || s.size() > 64) return false;
  if (std::isalpha(static_cast<unsigned char>(s[0])) == 0 && s[0] != '_') return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
  });
}

std::string Child(const std::string& where, std::string_view field, std::size_t index) {
  if (where.find('[') != std::string::npos) return fmt::format("{}.{}[{}]", where, field, index);
  return fmt::format("{}/{}/{}", where, field, index);
}

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) {
    if (!out.empty()) out += ", ";
    out += s;
  }
  return out;
}

}  // namespace

std::string Diagnostic::ToString() const {
  std::string out = where;
  if (!node_id.empty()) out += fmt::format(" (node {})", node_id);
  if (!out.empty()) out += ": ";
  if (!IsError()) out += "warning: ";
  return out + message;
}

GraphBuilder& GraphBuilder::Add(NodeSpec spec) {
  specs_.push_back(std::move(spec));
  return *this;
}

GraphBuilder& GraphBuilder::AddAction(std::string id, std::string subgoal,
                                      std::vector<std::string> inputs) {
  NodeSpec spec;
  spec.id = std::move(id);
  spec.type = "action";
  spec.inputs = std::move(inputs);
  spec.output = subgoal;
  spec.subgoal = std::move(subgoal);
  return Add(std::move(spec));
}

GraphBuilder& GraphBuilder::Report(Diagnostic diagnostic) {
  reported_.push_back(std::move(diagnostic));
  return *this;
}

GraphBuilder::Outcome GraphBuilder::Run() const {
  Outcome out = {InstructionGraph{}, reported_};
  auto& diags = out.diagnostics;
  auto error = [&](std::string where, std::string id, std::string message) {
    diags.push_back(
        {Diagnostic::Severity::kError, std::move(where), std::move(id), std::move(message)});
  };
  auto warn = [&](std::string where, std::string id, std::string message) {
    diags.push_back(
        {Diagnostic::Severity::kWarning, std::move(where), std::move(id), std::move(message)});
  };

  InstructionGraph& g = out.graph;
  std::vector<std::string> wheres;
  std::vector<bool> type_known;
  std::map<std::string, std::size_t> first_index;  // id -> first node with it

  // Pass 1: ids, types, outputs.
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const NodeSpec& spec = specs_[i];
    const std::string where = spec.where.empty() ? fmt::format("nodes[{}]", i) : spec.where;
    wheres.push_back(where);
    Node node;
    node.id = Trim(spec.id);
    if (node.id.empty()) {
      error(where, "",
            fmt::format("missing \"id\": give every node a unique id such as \"n{}\"", i + 1));
    } else if (auto [it, inserted] = first_index.emplace(node.id, i); !inserted) {
      error(where, node.id,
            fmt::format("duplicate id \"{}\" (already used by the node at {}); ids must be "
                        "unique",
                        node.id, wheres[it->second]));
    }
    const std::string type = Trim(spec.type);
    const auto match = ResolveNodeType(type);
    type_known.push_back(match.has_value());
    if (!match) {
      std::string known;
      for (const NodeTypeInfo& info : NodeTypes()) {
        if (!known.empty()) known += ", ";
        known += info.name;
      }
      error(where, node.id,
            type.empty() ? fmt::format("missing \"type\"; use one of: {}", known)
                         : fmt::format("unknown node type \"{}\"; use one of: {}", type, known));
    } else {
      node.type = match->type;
      if (!match->exact) {
        warn(where, node.id,
             fmt::format("node type \"{}\" read as \"{}\"", type, ToString(match->type)));
      }
    }
    node.payload = spec.payload;
    node.extra = spec.extra;
    node.output = spec.output;
    node.subgoal = Trim(spec.subgoal);
    if (node.IsPlanning() && match) {
      if (node.subgoal.empty()) node.subgoal = Trim(spec.output);
      if (node.output.empty()) node.output = node.subgoal;
      if (node.subgoal.empty()) {
        error(where, node.id,
              "missing \"output\": a planning (\"action\") node needs its subgoal in natural "
              "language, e.g. \"output\": \"Pick object_6 and place it on the table\"");
      }
    } else if (match && Trim(node.output).empty() && node.payload.is_null()) {
      error(where, node.id,
            fmt::format("missing \"output\": a {} node produces \"{}\"", ToString(node.type),
                        Info(node.type).output));
    }
    g.nodes_.push_back(std::move(node));
  }

  // The names each node's output can be referred to by.
  auto produces = [&](std::size_t j, std::string_view name) {
    const Node& n = g.nodes_[j];
    if (!type_known[j]) return false;
    if (!n.IsPlanning()) {
      const NodeTypeInfo& info = Info(n.type);
      if (info.output == name) return true;
      for (std::string_view alias : info.output_aliases) {
        if (alias == name) return true;
      }
    }
    const std::string out_text = Trim(n.output);
    return IsIdentifier(out_text) && out_text == name;
  };

  // Pass 2: inputs.
  g.inputs_.resize(g.nodes_.size());
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    Node& node = g.nodes_[i];
    const std::string& where = wheres[i];
    if (specs_[i].inputs.empty()) {
      warn(where, node.id,
           node.IsPlanning()
               ? "no \"inputs\"; a planning node normally reads [\"goal\", \"initial_state\"]"
               : "no \"inputs\"");
    }
    for (std::size_t k = 0; k < specs_[i].inputs.size(); ++k) {
      const std::string written = Trim(specs_[i].inputs[k]);
      const std::string in_where = Child(where, "inputs", k);
      node.inputs.push_back(written);
      if (written.empty()) {
        error(in_where, node.id, "empty input");
        continue;
      }
      InputRef ref;
      ref.written = written;
      std::optional<std::size_t> target;
      bool by_name = false;
      if (auto it = first_index.find(written); it != first_index.end()) {
        target = it->second;
      } else if (auto source = ResolveSource(written)) {
        ref.kind = InputRef::Kind::kSource;
        ref.source = source->source;
        if (!source->exact) {
          warn(in_where, node.id,
               fmt::format("input \"{}\" read as \"{}\"", written, ToString(source->source)));
        }
      } else {
        // the most recent earlier producer of that name, else a later one
        for (std::size_t j = i; j-- > 0;) {
          if (produces(j, written)) {
            target = j;
            break;
          }
        }
        for (std::size_t j = i + 1; !target && j < g.nodes_.size(); ++j) {
          if (produces(j, written)) target = j;
        }
        by_name = target.has_value();
        if (!target) {
          std::vector<std::string> earlier_ids;
          std::vector<std::string> earlier_outputs;
          for (std::size_t j = 0; j < i; ++j) {
            if (!g.nodes_[j].id.empty()) earlier_ids.push_back(g.nodes_[j].id);
            if (type_known[j] && !g.nodes_[j].IsPlanning()) {
              earlier_outputs.push_back(std::string(Info(g.nodes_[j].type).output));
            }
          }
          std::string message = fmt::format(
              "input \"{}\" refers to nothing: an input must be \"goal\", \"initial_state\", "
              "\"symbolic_constraint\", the id of an earlier node",
              written);
          message +=
              earlier_ids.empty() ? " (there is none)" : fmt::format(" ({})", Join(earlier_ids));
          message += " or the output of an earlier reasoning node";
          if (!earlier_outputs.empty()) message += fmt::format(" ({})", Join(earlier_outputs));
          error(in_where, node.id, message);
          continue;
        }
      }
      if (target) {
        ref.kind = InputRef::Kind::kNode;
        ref.node = *target;
        const std::string& target_id = g.nodes_[*target].id;
        if (*target == i) {
          error(in_where, node.id, fmt::format("node {} lists itself as an input", node.id));
          continue;
        }
        if (*target > i && !options_.allow_forward_references) {
          error(in_where, node.id,
                fmt::format("input \"{}\" {} node {} at {}, which comes later; inputs must refer "
                            "to earlier nodes, so list {} before {}",
                            written, by_name ? "is the output of" : "refers to", target_id,
                            wheres[*target], target_id, node.id));
          continue;
        }
      }
      auto& refs = g.inputs_[i];
      const bool duplicate = std::any_of(refs.begin(), refs.end(), [&](const InputRef& r) {
        return r.kind == ref.kind &&
               (r.kind == InputRef::Kind::kNode ? r.node == ref.node : r.source == ref.source);
      });
      if (duplicate) {
        warn(in_where, node.id, fmt::format("input \"{}\" is listed twice", written));
        continue;
      }
      refs.push_back(std::move(ref));
    }
  }

  // A reasoning node that does not read a source its type is defined over (the parameter range
  // node without the symbolic constraint) is suspicious but not invalid.
  for (std::size_t i = 0; i < g.nodes_.size(); ++i) {
    const Node& node = g.nodes_[i];
    if (!type_known[i] || node.IsPlanning() || specs_[i].inputs.empty()) continue;
    for (std::string_view expected : Info(node.type).inputs) {
      const auto source = ResolveSource(expected);
      if (!source) continue;
      const bool read =
          std::any_of(g.inputs_[i].begin(), g.inputs_[i].end(), [&](const InputRef& r) {
            return r.kind == InputRef::Kind::kSource && r.source == source->source;
          });
      if (!read) {
        warn(wheres[i], node.id,
             fmt::format("a {} normally reads \"{}\", which is not among its inputs",
                         ToString(node.type), expected));
      }
    }
  }

  // Topological order (lowest index first among ready nodes); what remains is on a cycle.
  const std::size_t n = g.nodes_.size();
  std::vector<bool> done(n, false);
  for (std::size_t placed = 0; placed < n; ++placed) {
    std::optional<std::size_t> ready;
    for (std::size_t i = 0; i < n && !ready; ++i) {
      if (done[i]) continue;
      const bool deps_done = std::all_of(
          g.inputs_[i].begin(), g.inputs_[i].end(),
          [&](const InputRef& r) { return r.kind == InputRef::Kind::kSource || done[r.node]; });
      if (deps_done) ready = i;
    }
    if (!ready) break;
    done[*ready] = true;
    g.topological_.push_back(*ready);
  }
  if (g.topological_.size() < n) {
    // walk inputs from an unplaced node until a node repeats: that is a cycle
    std::size_t at = 0;
    while (done[at]) ++at;
    std::vector<std::size_t> path;
    std::vector<int> seen(n, -1);
    while (seen[at] < 0) {
      seen[at] = static_cast<int>(path.size());
      path.push_back(at);
      for (const InputRef& r : g.inputs_[at]) {
        if (r.kind == InputRef::Kind::kNode && !done[r.node]) {
          at = r.node;
          break;
        }
      }
    }
    // the cycle in input -> consumer direction, started at its first listed node
    std::vector<std::size_t> ring;
    for (std::size_t p = path.size(); p-- > static_cast<std::size_t>(seen[at]);) {
      ring.push_back(path[p]);
    }
    std::rotate(ring.begin(), std::min_element(ring.begin(), ring.end()), ring.end());
    at = ring.front();
    std::vector<std::string> cycle;
    for (std::size_t r : ring) cycle.push_back(g.nodes_[r].id);
    cycle.push_back(g.nodes_[ring.front()].id);
    std::string arrow;
    for (const std::string& id : cycle) arrow += (arrow.empty() ? "" : " -> ") + id;
    error(wheres[at], g.nodes_[at].id,
          fmt::format("the inputs form a cycle: {} (each node is an input of the next); the "
                      "graph must be acyclic",
                      arrow));
  }

  if (specs_.empty()) {
    error("", "", "the graph has no nodes");
  } else if (std::none_of(g.nodes_.begin(), g.nodes_.end(),
                          [](const Node& node) { return node.IsPlanning(); })) {
    error("", "",
          "the graph has no planning (\"action\") nodes; list the subgoals as action "
          "nodes in execution order");
  }
  return out;
}

std::vector<Diagnostic> GraphBuilder::Validate() const { return Run().diagnostics; }

Result<BuiltGraph> GraphBuilder::Build(std::string_view source) const {
  Outcome outcome = Run();
  BuiltGraph built;
  std::vector<const Diagnostic*> errors;
  for (const Diagnostic& d : outcome.diagnostics) {
    if (d.IsError()) {
      errors.push_back(&d);
    } else {
      built.warnings.push_back(d);
    }
  }
  if (!errors.empty()) {
    std::string message = errors.size() == 1
                              ? std::string("instruction graph has 1 error:")
                              : fmt::format("instruction graph has {} errors:", errors.size());
    for (const Diagnostic* d : errors) message += "\n- " + d->ToString();
    return MakeError(ErrorCode::kParse, message, std::string(source));
  }
  built.graph = std::move(outcome.graph);
  return built;
}

}  // namespace ifl::graph
