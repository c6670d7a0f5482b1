#include "core/action.h"

#include <fmt/format.h>

namespace ifl {

namespace {
std::string ParamToString(const ActionParam& p) {
  if (const double* d = std::get_if<double>(&p)) return fmt::format("{:.4g}", *d);
  if (const std::string* s = std::get_if<std::string>(&p)) return fmt::format("\"{}\"", *s);
  return std::get<Pose>(p).ToString(3);
}
}  // namespace

std::string Action::ToString() const {
  std::string out = name + "([";
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (i > 0) out += ", ";
    out += ParamToString(params[i]);
  }
  return out + "])";
}

Json ToJson(const Action& action) {
  Json params = Json::array();
  for (const ActionParam& p : action.params) {
    if (const double* d = std::get_if<double>(&p)) {
      params.push_back(*d);
    } else if (const std::string* s = std::get_if<std::string>(&p)) {
      params.push_back(*s);
    } else {
      const Pose& pose = std::get<Pose>(p);
      const auto e = pose.Euler();
      params.push_back(Json{{"pose", {pose.position.x(), pose.position.y(), pose.position.z(),
                                      e[0], e[1], e[2]}}});
    }
  }
  return Json{{"name", action.name}, {"params", params}};
}

Result<Action> ActionFromJson(const Json& j, std::string_view where) {
  IFL_ASSIGN_OR_RETURN(std::string name, Field<std::string>(j, "name", where));
  if (!j.contains("params") || !j["params"].is_array()) {
    return MakeError(ErrorCode::kParse, "missing array field 'params'", std::string(where));
  }
  Action action{std::move(name), {}};
  const Json& params = j["params"];
  for (std::size_t i = 0; i < params.size(); ++i) {
    const Json& p = params[i];
    const std::string at = fmt::format("{}.params[{}]", where, i);
    if (p.is_number()) {
      action.params.emplace_back(p.get<double>());
    } else if (p.is_string()) {
      action.params.emplace_back(p.get<std::string>());
    } else if (p.is_object() && p.contains("pose") && p["pose"].is_array() &&
               p["pose"].size() == 6) {
      const Json& v = p["pose"];
      for (const Json& x : v) {
        if (!x.is_number()) return MakeError(ErrorCode::kParse, "pose values must be numbers", at);
      }
      action.params.emplace_back(Pose::FromXyzRpy(v[0].get<double>(), v[1].get<double>(),
                                                  v[2].get<double>(), v[3].get<double>(),
                                                  v[4].get<double>(), v[5].get<double>()));
    } else {
      return MakeError(ErrorCode::kParse,
                       "a parameter must be a number, a string or {\"pose\": [6 numbers]}", at);
    }
  }
  return action;
}

Json ToJson(const Plan& plan) {
  Json out = Json::array();
  for (const Action& a : plan) out.push_back(ToJson(a));
  return out;
}

Result<Plan> PlanFromJson(const Json& j, std::string_view where) {
  const Json* list = &j;
  std::string base(where);
  if (j.is_object() && j.contains("plan")) {
    list = &j["plan"];
    base += ".plan";
  }
  if (!list->is_array()) {
    return MakeError(ErrorCode::kParse, "expected a JSON array of actions", base);
  }
  Plan plan;
  for (std::size_t i = 0; i < list->size(); ++i) {
    IFL_ASSIGN_OR_RETURN(Action a, ActionFromJson((*list)[i], fmt::format("{}[{}]", base, i)));
    plan.push_back(std::move(a));
  }
  return plan;
}

}  // namespace ifl
