#include "methods/constraint_evidence.h"

#include <fmt/format.h>

#include <cctype>

#include "ccsp/ur5e_reach.h"
#include "constraints/plan_view.h"
#include "constraints/printer.h"
#include "methods/goal_instance.h"

namespace ifl::methods {

namespace {

using constraints::Truth;

// Numeric parameter values by name; a pose parameter p gives p.x, p.y, p.z.
std::map<std::string, double> NumericParameters(const std::vector<ccsp::ParameterInfo>& params,
                                                const program::ParameterVector& values) {
  std::map<std::string, double> out;
  for (std::size_t i = 0; i < params.size() && i < values.size(); ++i) {
    if (const double* v = std::get_if<double>(&values[i])) {
      out[params[i].name] = *v;
    } else if (const Pose* p = std::get_if<Pose>(&values[i])) {
      out[params[i].name + ".x"] = p->position.x();
      out[params[i].name + ".y"] = p->position.y();
      out[params[i].name + ".z"] = p->position.z();
    }
  }
  return out;
}

std::string Fraction(std::int64_t holds, std::int64_t checked, std::int64_t total,
                     std::string_view what) {
  std::string s = fmt::format("{}/{} {}", holds, checked, what);
  if (checked < total) s += fmt::format(" ({} not checkable)", total - checked);
  return s;
}

}  // namespace

std::string ConstraintEvidence::Summary() const {
  if (!checkable) return fmt::format("not checkable: {}", not_checkable);
  std::string s = fmt::format("holds on {} and {} samples",
                              Fraction(failing_holds, failing_checked, failing, "failing"),
                              Fraction(passing_holds, passing_checked, passing, "passing"));
  if (trace) s += fmt::format("; executed trace: {}", *trace ? "holds" : "false");
  if (contradicted) s += fmt::format("; CONTRADICTED by the evidence: {}", contradiction);
  return s;
}

std::map<std::string, std::string> RolesFromDiagnosis(std::string_view text,
                                                      const std::vector<std::string>& objects) {
  std::map<std::string, std::string> roles;
  auto ident = [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_';
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '?') continue;
    std::size_t j = i + 1;
    while (j < text.size() && ident(text[j])) ++j;
    if (j == i + 1) continue;
    const std::string role(text.substr(i + 1, j - i - 1));
    std::size_t k = j;
    while (k < text.size() && text[k] == ' ') ++k;
    std::size_t sep = 0;
    for (std::string_view s : {"=", ":", "->", "→", "is"}) {
      if (text.substr(k, s.size()) == s) {
        sep = s.size();
        break;
      }
    }
    if (sep == 0) continue;
    k += sep;
    while (k < text.size() && text[k] == ' ') ++k;
    std::size_t e = k;
    while (e < text.size() && ident(text[e])) ++e;
    const std::string object(text.substr(k, e - k));
    if (std::find(objects.begin(), objects.end(), object) != objects.end() &&
        !roles.contains(role)) {
      roles[role] = object;
    }
  }
  return roles;
}

constraints::WorldView InitialView(const domains::TaskInstance& instance) {
  if (const sim::Scene* scene = instance.ObservedTabletopScene()) return TabletopView(*scene);
  return DrawingView(Json::parse(instance.ObservedSceneJson().dump()));
}

std::shared_ptr<const constraints::RobotQueries> RobotOf(const domains::TaskInstance& instance) {
  if (instance.ObservedTabletopScene() == nullptr) return nullptr;
  static const auto reach = std::make_shared<const ccsp::Ur5eReach>();
  return reach;
}

std::vector<ConstraintEvidence> CheckEvidence(const constraints::Constraint& constraint,
                                              std::string_view text, const PlanCheck& check,
                                              const domains::TaskInstance& instance,
                                              const std::map<std::string, std::string>& roles) {
  const constraints::WorldView initial = InitialView(instance);
  const std::shared_ptr<const constraints::RobotQueries> robot = RobotOf(instance);
  const constraints::WorldView nothing;
  std::optional<constraints::WorldView> final_view;
  if (check.execution) {
    if (check.execution->world_state && instance.ObservedTabletopScene() != nullptr) {
      final_view = TabletopView(*instance.ObservedTabletopScene(), *check.execution->world_state);
    } else if (instance.ObservedTabletopScene() == nullptr) {
      final_view = DrawingView(check.execution->final_state);
    }
  }
  const bool goal_missed = check.outcome == CheckOutcome::kGoalNotMet;
  std::vector<ConstraintEvidence> out;
  for (std::size_t k = 0; k < constraint.atoms.size(); ++k) {
    constraints::Constraint one{{constraint.atoms[k]}};
    const std::string printed = constraints::Print(one);
    // Locate the atom in the model's text when it appears there; else in its printed form.
    const bool in_text =
        text.find(printed) != std::string_view::npos || constraint.atoms.size() == 1;
    constraints::Formula f =
        constraints::FormulaOf(one, in_text ? std::string(text) : printed, "constraint");
    if (in_text && constraint.atoms.size() > 1) {
      f.body_offset = static_cast<int>(text.find(printed));
    }
    ConstraintEvidence ev;
    ev.constraint = printed;
    constraints::EvaluationContext ctx;
    ctx.roles = roles;
    ctx.quantify_unbound_roles = true;
    ctx.robot = robot.get();
    std::string first_unchecked;
    auto judge = [&](std::int64_t& checked, std::int64_t& holds) {
      const constraints::Verdict v = constraints::Evaluate(f, ctx);
      if (!v.atoms.empty() && ev.where.empty()) ev.where = v.atoms.front().where;
      if (v.truth == Truth::kNotCheckable) {
        if (first_unchecked.empty()) first_unchecked = v.reason;
        return;
      }
      ++checked;
      if (v.truth == Truth::kTrue) ++holds;
    };
    if (check.ccsp) {
      for (const ccsp::SampleOutcome& s : check.ccsp->samples) {
        const bool pass = s.status == ccsp::SampleStatus::kFeasible;
        if (s.status == ccsp::SampleStatus::kNotEvaluated) continue;
        (pass ? ev.passing : ev.failing) += 1;
        ctx.parameters = NumericParameters(check.ccsp->parameters, s.values);
        std::optional<constraints::PlanReading> reading;
        if (s.status == ccsp::SampleStatus::kProgramError) {
          ctx.state = &nothing;  // no plan: only parameter atoms can be judged
          ctx.plan = nullptr;
          ctx.initial = nullptr;
        } else {
          reading = constraints::ReadPlan(s.plan, initial);
          ctx.state = &reading->predicted;
          ctx.plan = &reading->plan;
          ctx.initial = &initial;
        }
        if (pass) {
          judge(ev.passing_checked, ev.passing_holds);
        } else {
          judge(ev.failing_checked, ev.failing_holds);
        }
      }
    }
    if (final_view) {
      const constraints::PlanReading reading = constraints::ReadPlan(check.executed_plan, initial);
      ctx.state = &*final_view;
      ctx.plan = &reading.plan;
      ctx.initial = &initial;
      ctx.parameters = check.ccsp ? NumericParameters(check.ccsp->parameters, check.ccsp->values)
                                  : std::map<std::string, double>{};
      std::int64_t checked = 0, holds = 0;
      judge(checked, holds);
      if (checked > 0) ev.trace = holds > 0;
    }
    ev.checkable = ev.failing_checked + ev.passing_checked > 0 || ev.trace.has_value();
    if (!ev.checkable) {
      ev.not_checkable = first_unchecked.empty()
                             ? fmt::format("no sample or trace to judge it on ({})", ev.where)
                             : first_unchecked;
    }
    if (ev.failing_checked > 0 && ev.failing_holds == ev.failing_checked) {
      ev.contradicted = true;
      ev.contradiction = "it holds on every failing sample, so it excludes none of the failures";
    } else if (!goal_missed && ev.passing_checked > 0 && ev.failing_checked > 0 &&
               double(ev.failing_holds) / double(ev.failing_checked) >
                   double(ev.passing_holds) / double(ev.passing_checked)) {
      ev.contradicted = true;
      ev.contradiction = "it holds more often on failing than on passing samples";
    } else if (goal_missed && ev.trace && *ev.trace) {
      ev.contradicted = true;
      ev.contradiction = "it holds on the executed trace, yet the goal was not met";
    }
    out.push_back(std::move(ev));
  }
  return out;
}

std::string EvidenceText(const std::vector<ConstraintEvidence>& evidence) {
  if (evidence.empty()) return "";
  std::string out = "Evidence check of the constraint on this round's samples:\n";
  for (const ConstraintEvidence& e : evidence) {
    out += fmt::format("- {}: {}\n", e.constraint, e.Summary());
  }
  return out;
}

Json ToJson(const ConstraintEvidence& e) {
  Json j = {{"constraint", e.constraint},
            {"where", e.where},
            {"checkable", e.checkable},
            {"summary", e.Summary()},
            {"failing",
             {{"samples", e.failing}, {"checked", e.failing_checked}, {"holds", e.failing_holds}}},
            {"passing",
             {{"samples", e.passing}, {"checked", e.passing_checked}, {"holds", e.passing_holds}}},
            {"contradicted", e.contradicted}};
  if (!e.checkable) j["not_checkable"] = e.not_checkable;
  if (e.trace) j["trace"] = *e.trace;
  if (e.contradicted) j["contradiction"] = e.contradiction;
  return j;
}

}  // namespace ifl::methods
