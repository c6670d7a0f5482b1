#include "ccsp/ccsp_result.h"

namespace ifl::ccsp {

namespace {
std::string_view ShapeName(ValueShape s) {
  switch (s) {
    case ValueShape::kNumber:
      return "number";
    case ValueShape::kCategory:
      return "category";
    case ValueShape::kPose:
      return "pose";
  }
  return "unknown";
}
}  // namespace

std::string CcspResult::Feedback(const FeedbackOptions& options) const {
  if (feasible) return {};
  if (stopped.empty()) return FeedbackText(modes, options);
  return stopped + "\n" + FeedbackText(modes, options);
}

Json ToJson(const CcspTiming& t) {
  return Json{{"total_seconds", t.total_seconds},         {"ground_seconds", t.ground_seconds},
              {"simulate_seconds", t.simulate_seconds},   {"threads", t.threads},
              {"samples_evaluated", t.samples_evaluated}, {"batches", t.batches}};
}

Json ToJson(const CcspResult& r) {
  Json modes = Json::array();
  for (const ViolationMode& m : r.modes) modes.push_back(ToJson(m));
  Json params = Json::array();
  for (const ParameterInfo& p : r.parameters) {
    params.push_back(Json{{"name", p.name}, {"shape", ShapeName(p.shape)}});
  }
  Json j{{"strategy", r.strategy},
         {"budget", r.budget},
         {"feasible", r.feasible},
         {"samples_used", r.samples_used},
         {"parameters", params},
         {"modes", modes},
         {"statistics", ToJson(r.statistics)},
         {"timing", ToJson(r.timing)}};
  if (!r.stopped.empty()) j["stopped"] = r.stopped;
  if (r.solution_index) {
    j["solution_index"] = *r.solution_index;
    j["plan"] = ToJson(r.plan);
    // values as an action-param list, reusing the action JSON form
    j["values"] = ToJson(Action{"values", r.values})["params"];
  } else {
    j["solution_index"] = nullptr;
  }
  if (!r.guidance.is_null()) {
    j["guidance"] = r.guidance;
    j["redraws"] = r.redraws;
    if (r.generations > 0) j["generations"] = r.generations;
  }
  return j;
}

}  // namespace ifl::ccsp
