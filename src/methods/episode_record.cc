#include "methods/episode_record.h"

#include <fmt/core.h>

#include <algorithm>

#include "graph/graph_dot.h"
#include "graph/graph_json.h"

namespace ifl::methods {

namespace {

Json NodeList(const std::vector<graph::Node>& nodes) {
  Json out = Json::array();
  for (const auto& n : nodes) {
    out.push_back({{"id", n.id},
                   {"type", graph::ToString(n.type)},
                   {"text", n.IsPlanning() ? n.subgoal : n.output}});
  }
  return out;
}

}  // namespace

Json ToJson(const graph::GraphDiff& d) {
  Json changed = Json::array();
  for (const auto& c : d.changed) {
    changed.push_back({{"before", c.before.id}, {"after", c.after.id}, {"fields", c.fields}});
  }
  return {{"added", NodeList(d.added)},
          {"removed", NodeList(d.removed)},
          {"changed", changed},
          {"plan_order_changed", d.plan_order_changed},
          {"plan_before", d.plan_before},
          {"plan_after", d.plan_after},
          {"rewritten_subgoals", d.rewritten_subgoals},
          {"text", d.ToText()}};
}

Json GraphRecord(const graph::InstructionGraph& g, const graph::GraphDiff* diff) {
  Json subgoals = Json::array();
  for (const auto& s : g.Subgoals()) {
    subgoals.push_back({{"k", s.k}, {"node", s.node_id}, {"text", s.text}});
  }
  return {{"nodes", graph::GraphToJson(g)["nodes"]},
          {"dot", graph::ToDot(g)},
          {"subgoals", subgoals},
          {"diff", diff != nullptr ? ToJson(*diff) : Json(nullptr)}};
}

std::string EpisodeFileName(std::string_view method, std::string_view task, std::uint64_t seed) {
  return fmt::format("{}-{}-seed{}.json", method, task, seed);
}

bool HasPlanner(std::string_view method) {
  // The methods without an instruction graph (docs/methods.md); every other one has one.
  static constexpr std::string_view kGraphless[] = {"proc3s", "llm3", "cap", "cap-gaussian",
                                                    "instructflow-no-planner"};
  return std::find(std::begin(kGraphless), std::end(kGraphless), method) == std::end(kGraphless);
}

std::vector<std::string> MissingRecordFields(const Json& r) {
  std::vector<std::string> missing;
  auto need = [&](const Json& j, std::string_view key, Json::value_t type, std::string path) {
    auto it = j.find(std::string(key));
    const bool ok =
        it != j.end() &&
        (it->type() == type || (type == Json::value_t::number_float && it->is_number()) ||
         (type == Json::value_t::number_unsigned && it->is_number_integer()));
    if (!ok) missing.push_back(path + std::string(key));
    return ok;
  };
  using T = Json::value_t;
  if (!r.is_object()) return {"<record is not an object>"};
  need(r, "schema", T::string, "");
  need(r, "method", T::string, "");
  need(r, "task", T::string, "");
  need(r, "seed", T::number_unsigned, "");
  need(r, "goal", T::string, "");
  need(r, "llm", T::string, "");
  need(r, "options", T::object, "");
  need(r, "initial_state", T::string, "");
  need(r, "scene", T::object, "");
  need(r, "exchanges", T::array, "");
  need(r, "tokens", T::object, "");
  need(r, "timings", T::object, "");
  if (need(r, "result", T::object, "")) {
    need(r["result"], "success", T::boolean, "result.");
    need(r["result"], "status", T::string, "result.");
    need(r["result"], "feedback_rounds", T::number_unsigned, "result.");
    need(r["result"], "reason", T::string, "result.");
  }
  const std::string method = r.contains("method") && r["method"].is_string()
                                 ? r["method"].get<std::string>()
                                 : std::string();
  if (need(r, "rounds", T::array, "")) {
    for (std::size_t i = 0; i < r["rounds"].size(); ++i) {
      const Json& round = r["rounds"][i];
      const std::string p = fmt::format("rounds[{}].", i);
      need(round, "round", T::number_unsigned, p);
      need(round, "timings", T::object, p);
      // A round stopped by an agent error holds what was produced before it.
      const bool stopped = round.contains("error");
      if ((!stopped && HasPlanner(method)) || round.contains("graph")) {
        need(round, "graph", T::object, p);
      }
      if (!stopped || round.contains("program")) {
        if (need(round, "program", T::object, p)) {
          need(round["program"], "code", T::string, p + "program.");
          if (i > 0) need(round["program"], "diff", T::object, p + "program.");
        }
      }
      if (!stopped || round.contains("check")) {
        if (need(round, "check", T::object, p)) {
          need(round["check"], "outcome", T::string, p + "check.");
          if (!round["check"].contains("ccsp") || !round["check"].contains("goal")) {
            missing.push_back(p + "check.ccsp/goal");
          }
        }
      }
    }
  }
  for (std::size_t i = 0;
       r.contains("exchanges") && r["exchanges"].is_array() && i < r["exchanges"].size(); ++i) {
    const Json& e = r["exchanges"][i];
    const std::string p = fmt::format("exchanges[{}].", i);
    need(e, "role", T::string, p);
    need(e, "messages", T::array, p);
    need(e, "reply", T::string, p);
    need(e, "usage", T::object, p);
  }
  return missing;
}

Result<std::filesystem::path> WriteEpisodeRecord(const Json& record,
                                                 const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    return MakeError(ErrorCode::kIo,
                     fmt::format("cannot create {}: {}", dir.string(), ec.message()));
  }
  const auto path =
      dir / EpisodeFileName(record.value("method", "method"), record.value("task", "task"),
                            record.value("seed", std::uint64_t{0}));
  IFL_TRY(WriteFileAtomic(path, record.dump(2) + "\n"));
  return path;
}

}  // namespace ifl::methods
