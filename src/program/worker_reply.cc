#include "program/worker_reply.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace ifl::program {

namespace {

ProgramError ReplyError(ProgramErrorKind kind, std::string message) {
  return ProgramError{kind, std::move(message), {}, 0};
}

// The string at `key`, or `fallback` when it is missing or not a string (nlohmann's value()
// throws for a field of another type).
std::string StringOr(const Json& j, std::string_view key, std::string fallback) {
  if (!j.is_object()) return fallback;
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : fallback;
}

}  // namespace

ProgramError ErrorFromJson(const Json& j) {
  ProgramError e;
  if (!j.is_object()) return ReplyError(ProgramErrorKind::kInternal, "malformed error");
  e.kind = ProgramErrorKindFromString(StringOr(j, "kind", "internal"));
  e.message = StringOr(j, "message", "");
  e.traceback = StringOr(j, "traceback", "");
  // A line number, or 0 (unknown) for anything else, including one beyond an int.
  const auto line = j.find("line");
  if (line != j.end() && line->is_number_integer() && line->get<std::int64_t>() > 0 &&
      line->get<std::int64_t>() <= std::numeric_limits<int>::max()) {
    e.line = static_cast<int>(line->get<std::int64_t>());
  }
  return e;
}

std::expected<ParameterDomain, ProgramError> DomainFromJson(const Json& entries) {
  ParameterDomain out;
  if (!entries.is_array()) {
    return std::unexpected(ReplyError(ProgramErrorKind::kInternal, "malformed domain"));
  }
  for (const Json& e : entries) {
    if (!e.is_object()) {
      return std::unexpected(ReplyError(ProgramErrorKind::kInternal, "malformed domain entry"));
    }
    const std::string name = StringOr(e, "name", "");
    const std::string kind = StringOr(e, "kind", "");
    const std::string where = "gen_domain()['" + name + "']";
    auto invalid = [&](std::string msg) {
      return std::unexpected(ReplyError(ProgramErrorKind::kInvalid, where + ": " + msg));
    };
    if (kind == "continuous") {
      if (!e.contains("min") || !e.contains("max") || !e["min"].is_number() ||
          !e["max"].is_number()) {
        return invalid("ContinuousSampler(min, max) needs two numbers");
      }
      const double lo = e["min"].get<double>();
      const double hi = e["max"].get<double>();
      if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
        return invalid(fmt::format("ContinuousSampler({}, {}) needs min < max", lo, hi));
      }
      out.push_back({name, ContinuousSampler{lo, hi}});
    } else if (kind == "discrete") {
      if (!e.contains("values") || !e["values"].is_array() || e["values"].empty()) {
        return invalid("DiscreteSampler(values) needs a non-empty list of numbers or strings");
      }
      DiscreteSampler d;
      for (const Json& v : e["values"]) {
        if (v.is_number()) {
          d.values.emplace_back(v.get<double>());
        } else if (v.is_string()) {
          d.values.emplace_back(v.get<std::string>());
        } else {
          return invalid("DiscreteSampler values must be numbers or strings");
        }
      }
      out.push_back({name, std::move(d)});
    } else if (kind == "grasp") {
      GraspSampler g;
      if (e.contains("object") && !e["object"].is_null()) {
        if (!e["object"].is_string() || e["object"].get<std::string>().empty()) {
          return invalid("GraspSampler(object_name) needs an object name such as \"object_1\"");
        }
        g.object = e["object"].get<std::string>();
      }
      out.push_back({name, std::move(g)});
    } else {
      return invalid("unknown sampler kind '" + kind + "'");
    }
  }
  return out;
}

bool ReplyOk(const Json& reply) {
  if (!reply.is_object()) return false;
  const auto it = reply.find("ok");
  return it != reply.end() && it->is_boolean() && it->get<bool>();
}

std::string ReplyText(const Json& reply, std::string_view key) { return StringOr(reply, key, ""); }

}  // namespace ifl::program
