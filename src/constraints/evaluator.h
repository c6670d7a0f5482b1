// One evaluator of the constraint notation over world states (docs/constraints.md gives each
// predicate's exact formula): goal predicates of task files and the Constraint Generator's
// induced constraints share it.
//
// A formula is an optional prefix of quantifiers over object sets followed by a constraint
// (constraint.h): `∀ b ∈ blocks(red): Inside(b, bowl_red)` (ASCII: `forall b in blocks(red):`,
// `exists b in bowls():`). Every atom evaluates to true, false or "not checkable": an unknown
// predicate, a wrong arity, an unbound ?role, an unknown object, or a predicate that needs data
// the state lacks. Not-checkable atoms carry their location and are never guessed.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "constraints/constraint.h"
#include "constraints/robot_queries.h"
#include "constraints/world_view.h"
#include "core/error.h"

namespace ifl::constraints {

struct Quantifier {
  bool universal = true;  // ∀ (else ∃)
  std::string variable;   // "b"
  Term set;               // blocks(red), bowls(), objects(banana)
  bool distinct = false;  // skip objects bound to an earlier variable (implicit role quantifiers)
};

struct Formula {
  std::vector<Quantifier> quantifiers;
  Constraint body;
  std::string text;     // the source text
  std::string source;   // where it came from, for locations ("task.toml:predicates[2]")
  int body_offset = 0;  // character column (0-based) where the body starts in `text`
};

// Errors are located as "<source>:1:<column>".
Result<Formula> ParseFormula(std::string_view text, std::string_view source = "predicate");

enum class Truth { kTrue, kFalse, kNotCheckable };
std::string_view ToString(Truth truth);

// Tolerances of the formulas (docs/constraints.md). Defaults match the catalog's goal checks.
struct Tolerances {
  double contact = 0.006;     // m: |bottom(a) - top(b)| for On, as kLevelTolerance
  double rest_speed = 0.05;   // m/s: StableOn's "at rest"
  double unmoved = 0.01;      // m: Unmoved's displacement bound
  double equal = 1e-9;        // '=' and '≠' on measured values
  double clear_margin = 0.0;  // m: ClearOf(a, b) holds when Clearance(a, b) > this
};

struct EvaluationContext {
  const WorldView* state = nullptr;          // the state judged (required)
  const WorldView* initial = nullptr;        // the initial state (Unmoved, Moved, Displacement)
  const PlanView* plan = nullptr;            // the grounded plan (plan predicates; may be null)
  const RobotQueries* robot = nullptr;       // the robot's reach (Reachable; may be null)
  std::map<std::string, double> parameters;  // gen_domain parameter -> sampled value
  std::map<std::string, std::string> roles;  // ?role -> object name
  // Roles not in `roles`: false -> the atom is not checkable; true -> each unbound role is
  // universally quantified over objects() (distinct roles bind distinct objects).
  bool quantify_unbound_roles = false;
  Tolerances tolerances;
};

struct AtomVerdict {
  Truth truth = Truth::kNotCheckable;
  std::string text;    // the atom as printed, with bindings substituted
  std::string detail;  // measured values and the bound, or why it is not checkable
  std::string where;   // "<source>:1:<column>" of the atom's head
};

struct Verdict {
  Truth truth = Truth::kNotCheckable;
  std::string reason;                // one line naming objects and measured values
  std::vector<AtomVerdict> atoms;    // every atom evaluated (per binding for quantifiers)
  std::vector<std::string> objects;  // the objects the reason is about
};

Verdict Evaluate(const Formula& formula, const EvaluationContext& context);

// The roles of a formula that `context` leaves unbound (in first-seen order).
std::vector<std::string> UnboundRoles(const Formula& formula, const EvaluationContext& context);

// Wraps a Constraint Generator constraint as a formula (no quantifier prefix) located at
// `source`.
Formula FormulaOf(const Constraint& constraint, std::string text, std::string source);

// Every formula must hold: false if any is false, else not checkable if any is, else true.
Verdict EvaluateAll(const std::vector<Formula>& formulas, const EvaluationContext& context);

// The objects of a set term (blocks(red), bowls(), objects(), objects(banana)) in state order;
// an error for anything else.
Result<std::vector<std::string>> ResolveSet(const Term& set, const WorldView& state);

}  // namespace ifl::constraints
