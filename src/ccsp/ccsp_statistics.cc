#include "ccsp/ccsp_statistics.h"

#include <algorithm>
#include <cmath>

namespace ifl::ccsp {

namespace {
double Quantile(const std::vector<double>& sorted, double p) {
  const double pos = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double frac = pos - static_cast<double>(lo);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * frac;
}
}  // namespace

NumericSummary SummariseNumbers(std::vector<double> values) {
  NumericSummary s;
  s.count = static_cast<std::int64_t>(values.size());
  if (values.empty()) return s;
  // the mean is summed in sample order, before sorting, so it is reproducible
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  double sq = 0.0;
  for (double v : values) sq += (v - s.mean) * (v - s.mean);
  s.stddev = std::sqrt(sq / static_cast<double>(values.size()));
  std::sort(values.begin(), values.end());
  s.min = values.front();
  s.max = values.back();
  s.q10 = Quantile(values, 0.10);
  s.q25 = Quantile(values, 0.25);
  s.q50 = Quantile(values, 0.50);
  s.q75 = Quantile(values, 0.75);
  s.q90 = Quantile(values, 0.90);
  return s;
}

Json ToJson(const NumericSummary& s) {
  return Json{{"count", s.count},   {"min", s.min}, {"max", s.max}, {"mean", s.mean},
              {"stddev", s.stddev}, {"q10", s.q10}, {"q25", s.q25}, {"q50", s.q50},
              {"q75", s.q75},       {"q90", s.q90}};
}

Json ToJson(const ValueSummary& s) {
  Json j{{"count", s.count}};
  if (s.numeric) j["numeric"] = ToJson(*s.numeric);
  if (!s.categories.empty()) j["categories"] = s.categories;
  return j;
}

Json ToJson(const ParameterSummary& s) {
  Json by_mode = Json::array();
  for (const auto& [mode, v] : s.by_mode)
    by_mode.push_back(Json{{"mode", mode}, {"values", ToJson(v)}});
  return Json{{"name", s.name},
              {"type", s.numeric ? "numeric" : "categorical"},
              {"passing", ToJson(s.passing)},
              {"failing", ToJson(s.failing)},
              {"by_mode", by_mode}};
}

Json ToJson(const ConstraintCount& c) {
  Json by_step = Json::object();
  for (const auto& [step, n] : c.by_step) by_step[std::to_string(step)] = n;
  Json j{{"action", c.action}, {"message", c.message}, {"count", c.count}, {"by_step", by_step}};
  if (c.kind) j["kind"] = ToString(*c.kind);
  return j;
}

Json ToJson(const CcspStatistics& s) {
  Json constraints = Json::array();
  for (const ConstraintCount& c : s.constraints) constraints.push_back(ToJson(c));
  Json histogram = Json::object();
  for (const auto& [step, n] : s.failing_step_histogram) histogram[std::to_string(step)] = n;
  Json parameters = Json::array();
  for (const ParameterSummary& p : s.parameters) parameters.push_back(ToJson(p));
  return Json{{"samples", s.samples},         {"feasible", s.feasible},
              {"violating", s.violating},     {"program_errors", s.program_errors},
              {"empty_plans", s.empty_plans}, {"by_kind", s.by_kind},
              {"constraints", constraints},   {"failing_step_histogram", histogram},
              {"parameters", parameters}};
}

}  // namespace ifl::ccsp
