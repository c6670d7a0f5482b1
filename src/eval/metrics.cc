#include "eval/metrics.h"

#include <cmath>

namespace ifl::eval {

MeanStd ComputeMeanStd(std::span<const double> values) {
  MeanStd m;
  m.n = static_cast<int>(values.size());
  if (values.empty()) return m;
  double sum = 0.0;
  for (double v : values) sum += v;
  m.mean = sum / m.n;
  double sq = 0.0;
  for (double v : values) sq += (v - m.mean) * (v - m.mean);
  m.std = std::sqrt(sq / m.n);
  return m;
}

namespace {

CellMetrics Summarise(const std::string& task, const std::string& method,
                      const std::vector<const EpisodeSummary*>& episodes) {
  CellMetrics c;
  c.task = task;
  c.method = method;
  std::vector<double> rounds, wall, model, other, ccsp_t, calls, tokens, samples;
  for (const EpisodeSummary* e : episodes) {
    ++c.episodes;
    if (e->success) ++c.successes;
    rounds.push_back(e->feedback_rounds);
    if (e->wall_seconds) wall.push_back(*e->wall_seconds);
    if (e->model_seconds) model.push_back(*e->model_seconds);
    if (auto o = e->OtherSeconds()) other.push_back(*o);
    if (e->ccsp_seconds) ccsp_t.push_back(*e->ccsp_seconds);
    if (e->model_calls) {
      calls.push_back(*e->model_calls);
      c.total_model_calls += *e->model_calls;
    }
    if (auto t = e->TotalTokens()) {
      tokens.push_back(static_cast<double>(*t));
      c.total_tokens += *t;
    }
    if (e->ccsp_samples) {
      samples.push_back(static_cast<double>(*e->ccsp_samples));
      c.total_ccsp_samples += *e->ccsp_samples;
    }
  }
  c.feedback_rounds = ComputeMeanStd(rounds);
  c.wall_seconds = ComputeMeanStd(wall);
  c.model_seconds = ComputeMeanStd(model);
  c.other_seconds = ComputeMeanStd(other);
  c.ccsp_seconds = ComputeMeanStd(ccsp_t);
  c.model_calls = ComputeMeanStd(calls);
  c.tokens = ComputeMeanStd(tokens);
  c.ccsp_samples = ComputeMeanStd(samples);
  return c;
}

}  // namespace

std::map<CellKey, CellMetrics> Aggregate(std::span<const EpisodeSummary> episodes) {
  std::map<CellKey, std::vector<const EpisodeSummary*>> groups;
  for (const auto& e : episodes) groups[{e.key.task, e.key.method}].push_back(&e);
  std::map<CellKey, CellMetrics> cells;
  for (const auto& [key, group] : groups) cells[key] = Summarise(key.first, key.second, group);
  return cells;
}

CellMetrics AggregateMethod(std::span<const EpisodeSummary> episodes, const std::string& method) {
  std::vector<const EpisodeSummary*> group;
  for (const auto& e : episodes) {
    if (e.key.method == method) group.push_back(&e);
  }
  return Summarise("*", method, group);
}

}  // namespace ifl::eval
