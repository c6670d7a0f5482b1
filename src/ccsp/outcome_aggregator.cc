#include "ccsp/outcome_aggregator.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <variant>

#include "core/check.h"

namespace ifl::ccsp {

namespace {

// One summarised feature: a whole parameter (component -1) or a pose component 0..3
// (x, y, z, yaw).
struct Feature {
  std::string name;
  std::size_t parameter = 0;
  ValueShape shape = ValueShape::kNumber;
  int component = -1;
};

std::vector<Feature> Features(const std::vector<ParameterInfo>& parameters) {
  static constexpr const char* kPoseComponents[] = {"x", "y", "z", "yaw"};
  std::vector<Feature> out;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const ParameterInfo& p = parameters[i];
    if (p.shape == ValueShape::kPose) {
      for (int c = 0; c < 4; ++c) {
        out.push_back({fmt::format("{}.{}", p.name, kPoseComponents[c]), i, p.shape, c});
      }
    } else {
      out.push_back({p.name, i, p.shape, -1});
    }
  }
  return out;
}

std::string CategoryOf(const ActionParam& v) {
  if (const double* d = std::get_if<double>(&v)) return fmt::format("{}", *d);
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  return std::get<Pose>(v).ToString(3);
}

// Adds one sample's value of `f` to the accumulators.
void Collect(const Feature& f, const SampleOutcome& o, std::vector<double>& numbers,
             std::map<std::string, std::int64_t>& categories) {
  IFL_CHECK(f.parameter < o.values.size(), "a sample has {} values, the strategy declares more",
            o.values.size());
  const ActionParam& v = o.values[f.parameter];
  if (f.shape == ValueShape::kNumber) {
    if (const double* d = std::get_if<double>(&v)) {
      numbers.push_back(*d);
      return;
    }
  } else if (f.shape == ValueShape::kPose) {
    if (const Pose* p = std::get_if<Pose>(&v)) {
      numbers.push_back(f.component < 3 ? p->position[f.component] : p->Euler()[2]);
      return;
    }
  }
  ++categories[CategoryOf(v)];
}

ValueSummary Summarise(const Feature& f, std::span<const SampleOutcome> outcomes,
                       const std::vector<std::int64_t>& samples) {
  std::vector<double> numbers;
  ValueSummary s;
  for (std::int64_t i : samples)
    Collect(f, outcomes[static_cast<std::size_t>(i)], numbers, s.categories);
  s.count = static_cast<std::int64_t>(samples.size());
  if (!numbers.empty()) s.numeric = SummariseNumbers(std::move(numbers));
  return s;
}

// Counts one occurrence of a mode for `sample`, creating it on first sight.
ViolationMode& Touch(std::map<std::string, ViolationMode>& modes, ViolationMode proto,
                     std::int64_t sample) {
  auto [it, inserted] = modes.try_emplace(proto.Text(), std::move(proto));
  ViolationMode& m = it->second;
  if (inserted) m.first_sample = sample;
  ++m.count;
  return m;
}

}  // namespace

Aggregate AggregateOutcomes(std::span<const SampleOutcome> outcomes,
                            const std::vector<ParameterInfo>& parameters, int top_k) {
  Aggregate out;
  CcspStatistics& st = out.statistics;
  std::map<std::string, ViolationMode> modes;
  std::map<std::pair<std::string, std::string>, ConstraintCount> constraints;
  std::vector<std::vector<std::string>> sample_modes(outcomes.size());
  std::vector<std::int64_t> passing, failing;

  for (std::size_t idx = 0; idx < outcomes.size(); ++idx) {
    const SampleOutcome& o = outcomes[idx];
    const auto i = static_cast<std::int64_t>(idx);
    IFL_CHECK(o.status != SampleStatus::kNotEvaluated, "sample {} is counted but not evaluated", i);
    ++st.samples;
    if (o.status == SampleStatus::kFeasible) {
      ++st.feasible;
      passing.push_back(i);
      continue;
    }
    failing.push_back(i);
    if (o.status == SampleStatus::kViolation) {
      ++st.violating;
      ++st.failing_step_histogram[o.failing_step];
      std::set<std::string> seen_modes;
      std::set<std::string> seen_kinds;
      std::set<std::pair<std::string, std::string>> seen_constraints;
      for (const Violation& v : o.violations) {
        ViolationMode proto;
        proto.kind = ModeKind::kViolation;
        proto.step = o.failing_step;
        proto.action = o.failing_action;
        proto.message = v.message;
        proto.violation_kind = v.kind;
        const std::string text = proto.Text();
        if (seen_modes.insert(text).second) {
          Touch(modes, std::move(proto), i);
          sample_modes[idx].push_back(text);
        }
        if (seen_kinds.insert(std::string(ToString(v.kind))).second) {
          ++st.by_kind[std::string(ToString(v.kind))];
        }
        const std::pair key{o.failing_action, v.message};
        if (seen_constraints.insert(key).second) {
          ConstraintCount& c = constraints[key];
          c.action = o.failing_action;
          c.message = v.message;
          c.kind = v.kind;
          ++c.count;
          ++c.by_step[o.failing_step];
        }
      }
    } else {
      ViolationMode proto;
      if (o.status == SampleStatus::kProgramError) {
        ++st.program_errors;
        proto.kind = ModeKind::kProgramError;
        proto.message = ErrorSummaryLine(o.error);
      } else {
        ++st.empty_plans;
        proto.kind = ModeKind::kEmptyPlan;
        proto.message = "gen_plan returned an empty plan";
      }
      const std::string text = proto.Text();
      ViolationMode& m = Touch(modes, std::move(proto), i);
      if (m.first_sample == i) m.detail = o.error;
      sample_modes[idx].push_back(text);
      ConstraintCount& c = constraints[{std::string(), text}];
      c.message = text;
      ++c.count;
    }
  }

  for (auto& [text, m] : modes) out.modes.push_back(std::move(m));
  std::sort(out.modes.begin(), out.modes.end(), RanksBefore);

  for (auto& [key, c] : constraints) st.constraints.push_back(std::move(c));
  std::stable_sort(st.constraints.begin(), st.constraints.end(),
                   [](const ConstraintCount& a, const ConstraintCount& b) {
                     return a.count > b.count;  // ties keep the (action, message) order
                   });

  // samples per top mode, for the per-mode parameter summaries
  const std::size_t k = std::min(out.modes.size(), static_cast<std::size_t>(std::max(0, top_k)));
  std::vector<std::vector<std::int64_t>> mode_samples(k);
  for (std::size_t idx = 0; idx < outcomes.size(); ++idx) {
    for (const std::string& text : sample_modes[idx]) {
      for (std::size_t m = 0; m < k; ++m) {
        if (out.modes[m].Text() == text) mode_samples[m].push_back(static_cast<std::int64_t>(idx));
      }
    }
  }

  for (const Feature& f : Features(parameters)) {
    ParameterSummary p;
    p.name = f.name;
    p.numeric = f.shape != ValueShape::kCategory;
    p.passing = Summarise(f, outcomes, passing);
    p.failing = Summarise(f, outcomes, failing);
    for (std::size_t m = 0; m < k; ++m) {
      p.by_mode.emplace_back(out.modes[m].Text(), Summarise(f, outcomes, mode_samples[m]));
    }
    st.parameters.push_back(std::move(p));
  }
  return out;
}

}  // namespace ifl::ccsp
