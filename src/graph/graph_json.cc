#include "graph/graph_json.h"

#include <fmt/format.h>

#include <optional>
#include <vector>

#include "core/json_candidates.h"

namespace ifl::graph {
namespace {

// Reads one node object into a spec; field problems become diagnostics.
NodeSpec ReadNode(const Json& j, const std::string& where, GraphBuilder& builder) {
  NodeSpec spec;
  spec.where = where;
  auto report = [&](Diagnostic::Severity severity, std::string field_where, std::string message) {
    builder.Report({severity, std::move(field_where), spec.id, std::move(message)});
  };
  if (auto it = j.find("id"); it != j.end()) {
    if (it->is_string()) {
      spec.id = it->get<std::string>();
    } else if (it->is_number_integer()) {
      spec.id = it->dump();
      report(Diagnostic::Severity::kWarning, where + "/id",
             fmt::format("id {} is a number; read as \"{}\"", spec.id, spec.id));
    } else {
      report(Diagnostic::Severity::kError, where + "/id",
             fmt::format("\"id\" must be a string, found {}", it->type_name()));
    }
  }
  if (auto it = j.find("type"); it != j.end()) {
    if (it->is_string()) {
      spec.type = it->get<std::string>();
    } else {
      report(Diagnostic::Severity::kError, where + "/type",
             fmt::format("\"type\" must be a string, found {}", it->type_name()));
      spec.type.assign(1, '?');  // already reported; keeps "missing type" away
    }
  }
  const auto inputs_it = j.find("inputs");
  const auto input_it = j.find("input");
  auto read_inputs = [&](const Json& v, const std::string& field) {
    const std::string field_where = where + "/" + field;
    if (v.is_string()) {
      spec.inputs.push_back(v.get<std::string>());
    } else if (v.is_array()) {
      for (std::size_t k = 0; k < v.size(); ++k) {
        if (v[k].is_string()) {
          spec.inputs.push_back(v[k].get<std::string>());
        } else {
          report(Diagnostic::Severity::kError, fmt::format("{}/{}", field_where, k),
                 fmt::format("an input must be a string, found {}", v[k].type_name()));
        }
      }
    } else if (!v.is_null()) {
      report(Diagnostic::Severity::kError, field_where,
             fmt::format("\"{}\" must be an array of strings, found {}", field, v.type_name()));
    }
  };
  if (inputs_it != j.end()) read_inputs(*inputs_it, "inputs");
  if (input_it != j.end()) {
    if (inputs_it != j.end()) {
      report(Diagnostic::Severity::kWarning, where + "/input",
             "both \"inputs\" and \"input\" given; both are read");
    }
    read_inputs(*input_it, "input");
  }
  const char* output_key = j.contains("output")    ? "output"
                           : j.contains("outputs") ? "outputs"
                                                   : nullptr;
  if (output_key != nullptr) {
    const Json& v = j.at(output_key);
    if (v.is_string()) {
      spec.output = v.get<std::string>();
    } else if (!v.is_null()) {
      spec.payload = v;
      spec.output = v.dump();
    }
  }
  if (auto it = j.find("subgoal"); it != j.end()) {
    if (it->is_string()) {
      spec.subgoal = it->get<std::string>();
    } else {
      report(Diagnostic::Severity::kError, where + "/subgoal",
             fmt::format("\"subgoal\" must be a string, found {}", it->type_name()));
    }
  }
  for (const auto& [key, value] : j.items()) {
    if (key == "id" || key == "type" || key == "inputs" || key == "input" || key == "output" ||
        key == "outputs" || key == "subgoal") {
      continue;
    }
    if (spec.extra.is_null()) spec.extra = Json::object();
    spec.extra[key] = value;
  }
  return spec;
}

// The node array inside `json`, and its JSON path.
std::optional<std::pair<const Json*, std::string>> FindNodes(const Json& json,
                                                             const std::string& path) {
  if (json.is_array()) return std::make_pair(&json, path);
  if (!json.is_object()) return std::nullopt;
  for (const char* key : {"nodes", "instruction_graph", "graph", "computation_graph",
                          "updated_graph", "updated_instruction_graph"}) {
    if (auto it = json.find(key); it != json.end()) {
      if (auto found = FindNodes(*it, path + "/" + key)) return found;
    }
  }
  return std::nullopt;
}

bool LooksLikeGraph(const Json& json) {
  if (json.is_object() && json.contains("id") && json.contains("type")) return true;
  auto nodes = FindNodes(json, "");
  if (!nodes) return false;
  for (const Json& n : *nodes->first) {
    if (n.is_object() && (n.contains("id") || n.contains("type"))) return true;
  }
  return false;
}

}  // namespace

Json GraphToJson(const InstructionGraph& graph) {
  Json nodes = Json::array();
  for (const Node& n : graph.nodes()) {
    Json j = Json::object();
    if (n.extra.is_object()) j = n.extra;
    j["id"] = n.id;
    j["type"] = ToString(n.type);
    j["inputs"] = n.inputs;
    j["output"] = n.payload.is_null() ? Json(n.output) : n.payload;
    if (!n.subgoal.empty() && n.subgoal != n.output) j["subgoal"] = n.subgoal;
    nodes.push_back(std::move(j));
  }
  return Json{{"nodes", std::move(nodes)}};
}

Result<BuiltGraph> GraphFromJson(const Json& json, std::string_view source,
                                 const BuildOptions& options) {
  GraphBuilder builder(options);
  const std::string root = std::string(source) + "#";  // JSON pointers follow the '#'
  if (json.is_object() && json.contains("id") && json.contains("type") && !json.contains("nodes")) {
    builder.Add(ReadNode(json, root, builder));  // a single node
    return builder.Build(source);
  }
  const auto nodes = FindNodes(json, root);
  if (!nodes) {
    return MakeError(
        ErrorCode::kParse,
        fmt::format("expected a JSON array of nodes or an object {{\"nodes\": [...]}}, "
                    "found {}",
                    json.type_name()),
        std::string(source));
  }
  const auto& [array, path] = *nodes;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const Json& node = (*array)[i];
    const std::string where = fmt::format("{}/{}", path, i);
    if (!node.is_object()) {
      builder.Report({Diagnostic::Severity::kError, where, "",
                      fmt::format("expected a node object {{\"id\", \"type\", \"inputs\", "
                                  "\"output\"}}, found {}",
                                  node.type_name())});
      continue;
    }
    builder.Add(ReadNode(node, where, builder));
  }
  return builder.Build(source);
}

Result<BuiltGraph> ParseGraphJson(std::string_view text, std::string_view source,
                                  const BuildOptions& options) {
  IFL_ASSIGN_OR_RETURN(const Json json, ParseJson(text, source));
  return GraphFromJson(json, source, options);
}

Result<BuiltGraph> ParseGraphReply(std::string_view reply, const BuildOptions& options) {
  std::optional<BuiltGraph> best;
  std::optional<Error> graph_error;
  std::optional<Error> syntax_error;
  for (const JsonCandidate& c : FindJsonCandidates(reply)) {
    Json json;
    try {
      json = Json::parse(c.text.begin(), c.text.end(), nullptr, true, /*ignore_comments=*/true);
    } catch (const Json::parse_error& e) {
      if (!syntax_error && c.text.find("\"type\"") != std::string_view::npos) {
        const std::size_t at = c.offset + (e.byte > 0 ? e.byte - 1 : 0);
        const auto [line, column] = LineColumn(reply, at);
        std::string what = e.what();
        if (auto pos = what.find(": "); pos != std::string::npos) what = what.substr(pos + 2);
        syntax_error = Error{ErrorCode::kParse, "the graph is not valid JSON: " + what,
                             fmt::format("reply:{}:{}", line, column)};
      }
      continue;
    } catch (const Json::exception& e) {
      // out_of_range: a number beyond a double ("1e400"), thrown by parse() as well.
      if (!syntax_error && c.text.find("\"type\"") != std::string_view::npos) {
        std::string what = e.what();
        if (auto pos = what.find("] "); pos != std::string::npos) what = what.substr(pos + 2);
        const auto [line, column] = LineColumn(reply, c.offset);
        syntax_error = Error{ErrorCode::kParse, "the graph is not valid JSON: " + what,
                             fmt::format("reply:{}:{}", line, column)};
      }
      continue;
    }
    if (!LooksLikeGraph(json)) continue;
    const auto [line, column] = LineColumn(reply, c.offset);
    auto built = GraphFromJson(json, fmt::format("reply:{}:{}", line, column), options);
    if (!built) {
      graph_error = built.error();
      continue;
    }
    if (!best || built->graph.size() >= best->graph.size()) best = std::move(*built);
  }
  if (best) return std::move(*best);
  if (graph_error) return std::unexpected(*graph_error);
  if (syntax_error) return std::unexpected(*syntax_error);
  return MakeError(ErrorCode::kParse,
                   "no instruction graph found: expected a ```json block holding a JSON array "
                   "of nodes (or {\"nodes\": [...]}), each {\"id\", \"type\", \"inputs\", "
                   "\"output\"}",
                   "reply");
}

}  // namespace ifl::graph
