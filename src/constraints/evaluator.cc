#include "constraints/evaluator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "constraints/parser.h"
#include "constraints/printer.h"
#include "core/check.h"

namespace ifl::constraints {

namespace {

// Characters (UTF-8 code points) in the first `bytes` bytes of `text`.
int CharColumns(std::string_view text, std::size_t bytes) {
  int n = 0;
  for (std::size_t i = 0; i < bytes && i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++n;
  }
  return n;
}

bool IsIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

std::size_t SkipSpace(std::string_view t, std::size_t i) {
  while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i])) != 0) ++i;
  return i;
}

// Matches one of `words` at i (a word must not continue as an identifier); returns its length.
std::size_t MatchAny(std::string_view t, std::size_t i,
                     std::initializer_list<std::string_view> words) {
  for (std::string_view w : words) {
    if (t.substr(i, w.size()) != w) continue;
    const bool alpha = std::isalpha(static_cast<unsigned char>(w[0])) != 0;
    if (alpha && i + w.size() < t.size() && IsIdentChar(t[i + w.size()])) continue;
    return w.size();
  }
  return 0;
}

Error FormulaError(std::string_view source, std::string_view text, std::size_t at,
                   std::string message) {
  return Error{ErrorCode::kParse, std::move(message),
               fmt::format("{}:1:{}", source, CharColumns(text, at) + 1)};
}

// ---- measured values --------------------------------------------------------------------

struct Ctx {
  const EvaluationContext& ec;
  std::map<std::string, std::string> bound;  // quantified variables and roles
  std::set<std::string> objects;             // mentioned objects, for the verdict
};

// Why an atom cannot be evaluated (propagated as a value, not an Error: it is data).
struct NotCheckable {
  std::string why;
};

template <typename T>
using Eval = std::expected<T, NotCheckable>;

std::unexpected<NotCheckable> Unchecked(std::string why) {
  return std::unexpected(NotCheckable{std::move(why)});
}

// An object named by a term: a symbol (possibly a quantified variable) or a ?role.
Eval<const ObjectView*> ObjectOf(const Term& t, Ctx& c, const WorldView& state) {
  std::string name;
  if (t.kind == TermKind::kRole) {
    auto it = c.bound.find(t.name);
    if (it == c.bound.end()) return Unchecked(fmt::format("role ?{} is not bound", t.name));
    name = it->second;
  } else if (t.kind == TermKind::kSymbol) {
    auto it = c.bound.find(t.name);
    name = it != c.bound.end() ? it->second : t.name;
  } else {
    return Unchecked(fmt::format("'{}' is not an object", Print(t)));
  }
  const ObjectView* o = state.Find(name);
  if (o == nullptr) return Unchecked(fmt::format("no object '{}' in the state", name));
  c.objects.insert(o->name);
  return o;
}

// A point: an object's centre or a named point (table_center).
Eval<Vec3> PointOf(const Term& t, Ctx& c) {
  if (t.kind == TermKind::kSymbol && !c.bound.contains(t.name)) {
    auto it = c.ec.state->points.find(t.name);
    if (it != c.ec.state->points.end()) return it->second;
  }
  IFL_ASSIGN_OR_RETURN(const ObjectView* o, ObjectOf(t, c, *c.ec.state));
  return o->center;
}

bool IsNamedPoint(const Term& t, const Ctx& c) {
  return t.kind == TermKind::kSymbol && !c.bound.contains(t.name) &&
         c.ec.state->points.contains(t.name);
}

bool IsTable(const Term& t, const Ctx& c) {
  return t.kind == TermKind::kSymbol && t.name == "table" && !c.bound.contains(t.name);
}

// Lower case without underscores: how predicate and set names are matched.
std::string FoldedName(std::string_view s) {
  std::string out;
  for (char ch : s) {
    if (ch != '_') out += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  return out;
}

Eval<void> Arity(const Term& call, std::size_t lo, std::size_t hi) {
  if (call.args.size() < lo || call.args.size() > hi) {
    return Unchecked(fmt::format("{} takes {} argument{}, got {}", call.name,
                                 lo == hi ? fmt::format("{}", lo) : fmt::format("{}-{}", lo, hi),
                                 hi == 1 ? "" : "s", call.args.size()));
  }
  return {};
}

// Signed gap between two boxes: the Euclidean distance between them when they are apart, else
// minus the smallest penetration depth over the three axes.
double BoxClearance(const ObjectView& a, const ObjectView& b) {
  Vec3 gap;
  for (int i = 0; i < 3; ++i) {
    gap[i] = std::abs(a.center[i] - b.center[i]) - a.half_extents[i] - b.half_extents[i];
  }
  if (gap.maxCoeff() > 0.0) return gap.cwiseMax(0.0).norm();
  return gap.maxCoeff();
}

// Inside(a, c) of docs/constraints.md: a's centre within c's inscribed radius (xy), a's bottom
// between c's bottom (less the contact tolerance) and c's top.
bool InsideBox(const ObjectView& a, const ObjectView& container, double contact) {
  const double d = (a.center - container.center).head<2>().norm();
  const double radius = std::min(container.half_extents.x(), container.half_extents.y());
  return d <= radius && a.Bottom() >= container.Bottom() - contact && a.Bottom() <= container.Top();
}

Eval<double> Value(const Term& t, Ctx& c);
Term Substitute(const Term& t, const std::map<std::string, std::string>& bound);

// The objects a plan moves (picks or places), in first-seen order.
std::vector<std::string> PlanMovedObjects(const PlanView& plan) {
  std::vector<std::string> out;
  for (const PlanStepView& st : plan.steps) {
    for (const std::string& o : st.objects) {
      if (std::find(out.begin(), out.end(), o) == out.end()) out.push_back(o);
    }
  }
  return out;
}

// An object name from a symbol or role (bound or not); nullopt for an unbound role.
std::optional<std::string> NameOf(const Term& t, const Ctx& c) {
  auto it = c.bound.find(t.name);
  if (it != c.bound.end()) return it->second;
  if (t.kind == TermKind::kRole) return std::nullopt;
  return t.name;
}

// The first plan step an event term denotes, nullopt when it never happens: a step number
// (Before(0, 2)), an action on an object (pick(object_3), place(?top)), an action name
// (Before(pick, place)) or an object (the first step acting on it).
Eval<std::optional<int>> FirstStep(const Term& t, const Ctx& c) {
  const PlanView& plan = *c.ec.plan;
  auto first = [&](auto&& pred) -> std::optional<int> {
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
      if (pred(plan.steps[i])) return static_cast<int>(i);
    }
    return std::nullopt;
  };
  if (t.kind == TermKind::kNumber) {
    const int i = static_cast<int>(t.number);
    if (i < 0 || double(i) != t.number)
      return Unchecked(fmt::format("bad step number {}", t.number));
    if (i >= static_cast<int>(plan.steps.size())) return std::optional<int>{};
    return std::optional<int>{i};
  }
  if (t.kind == TermKind::kCall) {
    if (t.args.size() > 1) return Unchecked(fmt::format("{} names one object at most", Print(t)));
    const std::string action = FoldedName(t.name);
    std::optional<std::string> object;
    if (t.args.size() == 1) {
      if (t.args[0].kind != TermKind::kSymbol && t.args[0].kind != TermKind::kRole) {
        return Unchecked(fmt::format("'{}' is not an object", Print(t.args[0])));
      }
      object = NameOf(t.args[0], c);
      if (!object) return Unchecked(fmt::format("role ?{} is not bound", t.args[0].name));
    }
    return first([&](const PlanStepView& st) {
      return FoldedName(st.action) == action &&
             (!object ||
              std::find(st.objects.begin(), st.objects.end(), *object) != st.objects.end());
    });
  }
  if (t.kind != TermKind::kSymbol && t.kind != TermKind::kRole) {
    return Unchecked(fmt::format("'{}' is not a plan event", Print(t)));
  }
  std::optional<std::string> name = NameOf(t, c);
  if (!name) return Unchecked(fmt::format("role ?{} is not bound", t.name));
  if (c.ec.state->Find(*name) == nullptr) {
    const std::string action = FoldedName(*name);
    std::optional<int> s =
        first([&](const PlanStepView& st) { return FoldedName(st.action) == action; });
    if (s) return s;
  }
  return first([&](const PlanStepView& st) {
    return std::find(st.objects.begin(), st.objects.end(), *name) != st.objects.end();
  });
}

std::string StepText(const std::optional<int>& s) {
  return s ? fmt::format("step {}", *s) : std::string("never");
}

// Distance from q to a drawn line (in the plane).
double SegmentDistance(const Eigen::Vector2d& q, const Segment& seg) {
  const Eigen::Vector2d a = seg.a.head<2>(), b = seg.b.head<2>();
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((q - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - q).norm();
}

Eval<double> CountOf(const Term& call, Ctx& c) {
  IFL_TRY(Arity(call, 1, 2));
  auto members = ResolveSet(call.args[0], *c.ec.state);
  if (!members) return Unchecked(members.error().message);
  if (call.args.size() == 1) return double(members->size());
  return Unchecked("Count takes one set; use CountInside(set, container) or CountOn(set, support)");
}

struct Relation {
  bool holds = false;
  std::string detail;
};

Eval<Relation> RelationOf(std::string_view head, const Term& call, Ctx& c);

Eval<double> CountWhere(const Term& call, Ctx& c, std::string_view relation) {
  IFL_TRY(Arity(call, 2, 2));
  auto members = ResolveSet(call.args[0], *c.ec.state);
  if (!members) return Unchecked(members.error().message);
  int n = 0;
  for (const std::string& m : *members) {
    Term r = Term::Call(std::string(relation), {Term::Symbol(m), call.args[1]});
    IFL_ASSIGN_OR_RETURN(Relation rel, RelationOf(relation, r, c));
    if (rel.holds) ++n;
  }
  return double(n);
}

Eval<double> FunctionValue(const Term& call, Ctx& c) {
  const std::string h = FoldedName(call.name);
  const WorldView& s = *c.ec.state;
  if (h == "distance" || h == "dist" || h == "distancexy") {
    IFL_TRY(Arity(call, 2, 2));
    IFL_ASSIGN_OR_RETURN(Vec3 a, PointOf(call.args[0], c));
    IFL_ASSIGN_OR_RETURN(Vec3 b, PointOf(call.args[1], c));
    // Named points are places on the table: distances to them are measured in the table plane.
    if (h == "distancexy" || IsNamedPoint(call.args[0], c) || IsNamedPoint(call.args[1], c)) {
      return (a - b).head<2>().norm();
    }
    return (a - b).norm();
  }
  if (h == "offsetx" || h == "offsety" || h == "offsetz") {
    IFL_TRY(Arity(call, 2, 2));
    IFL_ASSIGN_OR_RETURN(Vec3 a, PointOf(call.args[0], c));
    IFL_ASSIGN_OR_RETURN(Vec3 b, PointOf(call.args[1], c));
    const int axis = h == "offsetx" ? 0 : h == "offsety" ? 1 : 2;
    return a[axis] - b[axis];
  }
  if (h == "height") {
    IFL_TRY(Arity(call, 1, 1));
    IFL_ASSIGN_OR_RETURN(const ObjectView* a, ObjectOf(call.args[0], c, s));
    return a->Top() - s.table_z;
  }
  if (h == "x" || h == "y" || h == "z") {
    IFL_TRY(Arity(call, 1, 1));
    IFL_ASSIGN_OR_RETURN(Vec3 a, PointOf(call.args[0], c));
    return a[h == "x" ? 0 : h == "y" ? 1 : 2];
  }
  if (h == "clearance") {
    IFL_TRY(Arity(call, 2, 2));
    IFL_ASSIGN_OR_RETURN(const ObjectView* a, ObjectOf(call.args[0], c, s));
    IFL_ASSIGN_OR_RETURN(const ObjectView* b, ObjectOf(call.args[1], c, s));
    return BoxClearance(*a, *b);
  }
  if (h == "displacement") {
    IFL_TRY(Arity(call, 1, 1));
    if (c.ec.initial == nullptr) return Unchecked("Displacement needs the initial state");
    IFL_ASSIGN_OR_RETURN(const ObjectView* a, ObjectOf(call.args[0], c, s));
    IFL_ASSIGN_OR_RETURN(const ObjectView* a0, ObjectOf(call.args[0], c, *c.ec.initial));
    return (a->center - a0->center).norm();
  }
  if (h == "linecount") {
    IFL_TRY(Arity(call, 0, 0));
    return double(s.lines.size());
  }
  if (h == "actioncount" || h == "numactions" || h == "planlength") {
    IFL_TRY(Arity(call, 0, 1));
    if (c.ec.plan == nullptr) return Unchecked(fmt::format("{} needs a plan", call.name));
    if (call.args.empty()) return double(c.ec.plan->steps.size());
    if (call.args[0].kind != TermKind::kSymbol) {
      return Unchecked(fmt::format("{} takes an action name", call.name));
    }
    const std::string action = FoldedName(call.args[0].name);
    return double(
        std::count_if(c.ec.plan->steps.begin(), c.ec.plan->steps.end(),
                      [&](const PlanStepView& st) { return FoldedName(st.action) == action; }));
  }
  if (h == "movedcount") {
    IFL_TRY(Arity(call, 0, 0));
    if (c.ec.plan == nullptr) return Unchecked("MovedCount needs a plan");
    return double(PlanMovedObjects(*c.ec.plan).size());
  }
  if (h == "count") return CountOf(call, c);
  if (h == "countinside") return CountWhere(call, c, "Inside");
  if (h == "counton") return CountWhere(call, c, "On");
  // place_z(?middle_block): a gen_domain parameter written as a call; the arguments only say
  // which object the parameter is about.
  if (auto it = c.ec.parameters.find(call.name); it != c.ec.parameters.end()) return it->second;
  return Unchecked(fmt::format("unknown function '{}'", call.name));
}

Eval<double> Value(const Term& t, Ctx& c) {
  switch (t.kind) {
    case TermKind::kNumber:
      return t.number;
    case TermKind::kNegate: {
      IFL_ASSIGN_OR_RETURN(double v, Value(t.args[0], c));
      return -v;
    }
    case TermKind::kArithmetic: {
      IFL_ASSIGN_OR_RETURN(double a, Value(t.args[0], c));
      IFL_ASSIGN_OR_RETURN(double b, Value(t.args[1], c));
      if (t.name == "+") return a + b;
      if (t.name == "-") return a - b;
      if (t.name == "*") return a * b;
      if (b == 0.0) return Unchecked("division by zero");
      return a / b;
    }
    case TermKind::kCall:
      return FunctionValue(t, c);
    case TermKind::kSymbol: {
      if (!c.bound.contains(t.name)) {
        auto it = c.ec.parameters.find(t.name);
        if (it != c.ec.parameters.end()) return it->second;
      }
      if (c.ec.parameters.empty()) {
        return Unchecked(fmt::format("'{}' has no value in a world state (a parameter?)", t.name));
      }
      return Unchecked(fmt::format("'{}' is neither a gen_domain parameter nor a value", t.name));
    }
    case TermKind::kRole:
      return Unchecked(fmt::format("role ?{} has no value", t.name));
    case TermKind::kInterval:
      return Unchecked("an interval is not a value");
  }
  return Unchecked("unsupported term");
}

// ---- relations --------------------------------------------------------------------------

Eval<Relation> OnRelation(const Term& call, Ctx& c, bool require_rest) {
  IFL_TRY(Arity(call, 2, 2));
  const WorldView& s = *c.ec.state;
  const double tol = c.ec.tolerances.contact;
  IFL_ASSIGN_OR_RETURN(const ObjectView* a, ObjectOf(call.args[0], c, s));
  Relation r;
  if (IsTable(call.args[1], c)) {
    const double gap = a->Bottom() - s.table_z;
    r.holds = std::abs(gap) <= tol;
    r.detail = fmt::format("{} bottom {:.4f} m above the table (|Δ| ≤ {})", a->name, gap, tol);
  } else {
    IFL_ASSIGN_OR_RETURN(const ObjectView* b, ObjectOf(call.args[1], c, s));
    const double gap = a->Bottom() - b->Top();
    const double dx = a->center.x() - b->center.x(), dy = a->center.y() - b->center.y();
    const bool over = std::abs(dx) <= b->half_extents.x() && std::abs(dy) <= b->half_extents.y();
    r.holds = std::abs(gap) <= tol && over;
    r.detail = fmt::format(
        "{} bottom {:.4f} vs {} top {:.4f} (|Δ| {:.4f}, ≤ {}), centre offset ({:.4f}, {:.4f}) "
        "{} footprint ±({:.4f}, {:.4f})",
        a->name, a->Bottom(), b->name, b->Top(), std::abs(gap), tol, dx, dy,
        over ? "within" : "outside", b->half_extents.x(), b->half_extents.y());
  }
  if (require_rest && r.holds) {
    if (!a->speed) return Unchecked(fmt::format("the state has no velocity of {}", a->name));
    const bool rest = *a->speed <= c.ec.tolerances.rest_speed;
    r.holds = rest;
    r.detail += fmt::format(", speed {:.3f} m/s (≤ {})", *a->speed, c.ec.tolerances.rest_speed);
  }
  return r;
}

Eval<Relation> RelationOf(std::string_view head, const Term& call, Ctx& c) {
  const std::string h = FoldedName(head);
  const WorldView& s = *c.ec.state;
  if (h == "on") return OnRelation(call, c, false);
  if (h == "stableon") return OnRelation(call, c, true);
  if (h == "inside") {
    IFL_TRY(Arity(call, 2, 2));
    IFL_ASSIGN_OR_RETURN(const ObjectView* a, ObjectOf(call.args[0], c, s));
    IFL_ASSIGN_OR_RETURN(const ObjectView* b, ObjectOf(call.args[1], c, s));
    const double d = (a->center - b->center).head<2>().norm();
    const double radius = std::min(b->half_extents.x(), b->half_extents.y());
    const double lo = b->Bottom() - c.ec.tolerances.contact;
    const bool holds = InsideBox(*a, *b, c.ec.tolerances.contact);
    return Relation{holds, fmt::format("{} centre {:.4f} m (xy) from {} centre (≤ {:.4f}), bottom "
                                       "{:.4f} in [{:.4f}, {:.4f}]",
                                       a->name, d, b->name, radius, a->Bottom(), lo, b->Top())};
  }
  if (h == "above" || h == "below") {
    IFL_TRY(Arity(call, 2, 2));
    IFL_ASSIGN_OR_RETURN(const ObjectView* a0, ObjectOf(call.args[0], c, s));
    IFL_ASSIGN_OR_RETURN(const ObjectView* b0, ObjectOf(call.args[1], c, s));
    const ObjectView* a = h == "above" ? a0 : b0;
    const ObjectView* b = h == "above" ? b0 : a0;
    const double dx = std::abs(a->center.x() - b->center.x());
    const double dy = std::abs(a->center.y() - b->center.y());
    const bool overlap = dx < a->half_extents.x() + b->half_extents.x() &&
                         dy < a->half_extents.y() + b->half_extents.y();
    const bool higher = a->Bottom() >= b->Top() - c.ec.tolerances.contact;
    return Relation{overlap && higher,
                    fmt::format("{} bottom {:.4f} vs {} top {:.4f} (tolerance {}), footprints {}",
                                a->name, a->Bottom(), b->name, b->Top(), c.ec.tolerances.contact,
                                overlap ? "overlap" : "do not overlap")};
  }
  if (h == "clearof") {
    IFL_TRY(Arity(call, 2, 3));
    IFL_ASSIGN_OR_RETURN(const ObjectView* a, ObjectOf(call.args[0], c, s));
    IFL_ASSIGN_OR_RETURN(const ObjectView* b, ObjectOf(call.args[1], c, s));
    double margin = c.ec.tolerances.clear_margin;
    if (call.args.size() == 3) {
      IFL_ASSIGN_OR_RETURN(margin, Value(call.args[2], c));
    }
    const double gap = BoxClearance(*a, *b);
    return Relation{gap > margin, fmt::format("clearance between {} and {} {:.4f} m (> {})",
                                              a->name, b->name, gap, margin)};
  }
  if (h == "before" || h == "after" || h == "order") {
    if (h == "order") {
      IFL_TRY(Arity(call, 2, 64));
    } else {
      IFL_TRY(Arity(call, 2, 2));
    }
    if (c.ec.plan == nullptr) return Unchecked(fmt::format("{} needs a plan", head));
    std::vector<std::optional<int>> steps;
    std::string detail;
    for (const Term& a : call.args) {
      IFL_ASSIGN_OR_RETURN(std::optional<int> at, FirstStep(a, c));
      steps.push_back(at);
      detail += fmt::format("{}{} at {}", detail.empty() ? "" : ", ", Print(Substitute(a, c.bound)),
                            StepText(at));
    }
    if (h == "after") std::swap(steps[0], steps[1]);
    bool holds = true;
    for (std::size_t i = 0; i + 1 < steps.size(); ++i) {
      holds = holds && steps[i] && steps[i + 1] && *steps[i] < *steps[i + 1];
    }
    return Relation{holds, detail};
  }
  if (h == "moves") {
    IFL_TRY(Arity(call, 1, 1));
    if (c.ec.plan == nullptr) return Unchecked("Moves needs a plan");
    std::optional<std::string> name = NameOf(call.args[0], c);
    if (!name) return Unchecked(fmt::format("role ?{} is not bound", call.args[0].name));
    const std::vector<std::string> moved = PlanMovedObjects(*c.ec.plan);
    const bool holds = std::find(moved.begin(), moved.end(), *name) != moved.end();
    return Relation{
        holds, fmt::format(
                   "the plan moves {} object{}{}", moved.size(), moved.size() == 1 ? "" : "s",
                   holds ? fmt::format(", {} among them", *name) : fmt::format(", not {}", *name))};
  }
  if ((h == "unmoved" || h == "moved") && c.ec.initial == nullptr && c.ec.plan != nullptr) {
    IFL_TRY(Arity(call, 1, 1));
    std::optional<std::string> name = NameOf(call.args[0], c);
    if (!name) return Unchecked(fmt::format("role ?{} is not bound", call.args[0].name));
    const std::vector<std::string> moved = PlanMovedObjects(*c.ec.plan);
    const bool moves = std::find(moved.begin(), moved.end(), *name) != moved.end();
    return Relation{h == "moved" ? moves : !moves,
                    fmt::format("the plan {} {}", moves ? "moves" : "does not move", *name)};
  }
  if (h == "unmoved" || h == "moved") {
    IFL_TRY(Arity(call, 1, 1));
    if (c.ec.initial == nullptr) return Unchecked(fmt::format("{} needs the initial state", head));
    IFL_ASSIGN_OR_RETURN(const ObjectView* a, ObjectOf(call.args[0], c, s));
    IFL_ASSIGN_OR_RETURN(const ObjectView* a0, ObjectOf(call.args[0], c, *c.ec.initial));
    const double d = (a->center - a0->center).norm();
    const bool still = d <= c.ec.tolerances.unmoved;
    return Relation{
        h == "unmoved" ? still : !still,
        fmt::format("{} moved {:.4f} m (unmoved: ≤ {})", a->name, d, c.ec.tolerances.unmoved)};
  }
  if (h == "avoids" || h == "encloses") {
    IFL_TRY(Arity(call, 1, 1));
    IFL_ASSIGN_OR_RETURN(const ObjectView* o, ObjectOf(call.args[0], c, s));
    const Eigen::Vector2d q = o->center.head<2>();
    const double r = o->half_extents.x();
    double nearest = std::numeric_limits<double>::infinity();
    int crossings = 0;
    for (const Segment& seg : s.lines) {
      nearest = std::min(nearest, SegmentDistance(q, seg));
      const double ya = seg.a.y() - q.y(), yb = seg.b.y() - q.y();
      if ((ya > 0) != (yb > 0)) {  // the ray from q towards +x crosses this segment?
        const double x = seg.a.x() + (seg.b.x() - seg.a.x()) * (-ya) / (yb - ya);
        if (x > q.x()) ++crossings;
      }
    }
    const bool clear = nearest > r;
    if (h == "avoids") {
      return Relation{clear, fmt::format("nearest line {:.3f} from {} centre (radius {:.3f})",
                                         nearest, o->name, r)};
    }
    const bool inside = crossings % 2 == 1;
    return Relation{inside && clear,
                    fmt::format("{} centre {} the drawn figure ({} crossing{} of a ray), nearest "
                                "line {:.3f} (radius {:.3f})",
                                o->name, inside ? "inside" : "outside", crossings,
                                crossings == 1 ? "" : "s", nearest, r)};
  }
  if (h == "closed") {
    IFL_TRY(Arity(call, 0, 0));
    // Every endpoint meets an endpoint of another line within kJoin (canvas units).
    constexpr double kJoin = 0.5;
    int open_ends = 0;
    for (std::size_t i = 0; i < s.lines.size(); ++i) {
      for (const Vec3& e : {s.lines[i].a, s.lines[i].b}) {
        bool joined = false;
        for (std::size_t j = 0; j < s.lines.size() && !joined; ++j) {
          if (j == i) continue;
          joined = (e - s.lines[j].a).norm() <= kJoin || (e - s.lines[j].b).norm() <= kJoin;
        }
        if (!joined) ++open_ends;
      }
    }
    return Relation{
        s.lines.size() >= 3 && open_ends == 0,
        fmt::format("{} line{}, {} open end{} (joined within {})", s.lines.size(),
                    s.lines.size() == 1 ? "" : "s", open_ends, open_ends == 1 ? "" : "s", kJoin)};
  }
  if (h == "reachable") {
    IFL_TRY(Arity(call, 1, 2));
    if (call.args.size() == 2 &&
        !(call.args[1].kind == TermKind::kSymbol && (FoldedName(call.args[1].name) == "gripper" ||
                                                     FoldedName(call.args[1].name) == "robot"))) {
      return Unchecked(
          fmt::format("Reachable's second argument is the gripper, not '{}'", Print(call.args[1])));
    }
    if (c.ec.robot == nullptr) {
      return Unchecked("Reachable needs the robot's kinematics, which this check does not have");
    }
    IFL_ASSIGN_OR_RETURN(const ObjectView* a, ObjectOf(call.args[0], c, s));
    std::string detail;
    const bool reachable = c.ec.robot->Reachable(a->center, detail);
    return Relation{reachable,
                    fmt::format("the pick of {} at ({:.4f}, {:.4f}, {:.4f}): {}", a->name,
                                a->center.x(), a->center.y(), a->center.z(), detail)};
  }
  if (h == "collisionfree") {
    IFL_TRY(Arity(call, 1, 2));
    IFL_ASSIGN_OR_RETURN(const ObjectView* a, ObjectOf(call.args[0], c, s));
    std::vector<const ObjectView*> others;
    if (call.args.size() == 2) {
      IFL_ASSIGN_OR_RETURN(const ObjectView* b, ObjectOf(call.args[1], c, s));
      if (b == a) return Unchecked(fmt::format("CollisionFree of {} with itself", a->name));
      others.push_back(b);
    } else {
      for (const ObjectView& o : s.objects) {
        if (&o != a) others.push_back(&o);
      }
    }
    // Two boxes collide when they interpenetrate by more than the contact tolerance (resting
    // on each other is contact, not collision); an object inside a container does not collide
    // with the container.
    const double tol = c.ec.tolerances.contact;
    std::string hits;
    double deepest = std::numeric_limits<double>::infinity();
    for (const ObjectView* o : others) {
      const double gap = BoxClearance(*a, *o);
      const bool contained = (o->category == "bowl" && InsideBox(*a, *o, tol)) ||
                             (a->category == "bowl" && InsideBox(*o, *a, tol));
      if (gap < -tol && !contained) {
        hits += fmt::format("{}{} ({:.4f} m deep)", hits.empty() ? "" : ", ", o->name, -gap);
      }
      if (!contained) deepest = std::min(deepest, gap);
    }
    if (!hits.empty()) {
      return Relation{
          false, fmt::format("{} interpenetrates {} (contact tolerance {})", a->name, hits, tol)};
    }
    return Relation{true, others.empty() || !std::isfinite(deepest)
                              ? fmt::format("{} has nothing to collide with", a->name)
                              : fmt::format("{}: smallest clearance {:.4f} m (collision below "
                                            "-{})",
                                            a->name, deepest, tol)};
  }
  if (h == "held") {
    IFL_TRY(Arity(call, 1, 1));
    IFL_ASSIGN_OR_RETURN(const ObjectView* a, ObjectOf(call.args[0], c, s));
    const bool held = s.held && *s.held == a->name;
    return Relation{held, fmt::format("the gripper holds {}", s.held ? *s.held : "nothing")};
  }
  return Unchecked(fmt::format("unknown predicate '{}'", head));
}

bool Compare(double v, CompareOp op, double rhs, double eq) {
  switch (op) {
    case CompareOp::kLess:
      return v < rhs;
    case CompareOp::kLessEqual:
      return v <= rhs;
    case CompareOp::kGreater:
      return v > rhs;
    case CompareOp::kGreaterEqual:
      return v >= rhs;
    case CompareOp::kEqual:
      return std::abs(v - rhs) <= eq;
    case CompareOp::kNotEqual:
      return std::abs(v - rhs) > eq;
    case CompareOp::kIn:
    case CompareOp::kNotIn:
      break;
  }
  return false;
}

Eval<Relation> ComparisonOf(const Atom& atom, Ctx& c) {
  IFL_ASSIGN_OR_RETURN(double v, Value(atom.lhs, c));
  if (atom.op == CompareOp::kIn || atom.op == CompareOp::kNotIn) {
    if (atom.rhs.kind != TermKind::kInterval) {
      return Unchecked(fmt::format("'{}' needs an interval on its right", ToString(atom.op)));
    }
    IFL_ASSIGN_OR_RETURN(double lo, Value(atom.rhs.args[0], c));
    IFL_ASSIGN_OR_RETURN(double hi, Value(atom.rhs.args[1], c));
    const bool in =
        (atom.rhs.lower_open ? v > lo : v >= lo) && (atom.rhs.upper_open ? v < hi : v <= hi);
    return Relation{
        atom.op == CompareOp::kIn ? in : !in,
        fmt::format("{} = {:.4f}, interval {}{:.4f}, {:.4f}{}", Print(atom.lhs), v,
                    atom.rhs.lower_open ? '(' : '[', lo, hi, atom.rhs.upper_open ? ')' : ']')};
  }
  IFL_ASSIGN_OR_RETURN(double rhs, Value(atom.rhs, c));
  return Relation{
      Compare(v, atom.op, rhs, c.ec.tolerances.equal),
      fmt::format("{} = {:.4f} ({} {:.4f})", Print(atom.lhs), v, ToString(atom.op), rhs)};
}

// Replaces quantified variables by the bound object names, for printing.
Term Substitute(const Term& t, const std::map<std::string, std::string>& bound) {
  Term out = t;
  if ((t.kind == TermKind::kSymbol || t.kind == TermKind::kRole) && bound.contains(t.name)) {
    return Term::Symbol(bound.at(t.name));
  }
  for (Term& a : out.args) a = Substitute(a, bound);
  return out;
}

// The location of the k-th atom's head in the formula text (searched left to right).
std::string AtomWhere(const Formula& f, std::size_t k) {
  std::size_t pos = static_cast<std::size_t>(f.body_offset);
  std::size_t found = pos;
  for (std::size_t i = 0; i <= k && i < f.body.atoms.size(); ++i) {
    const std::string head(f.body.atoms[i].HeadName());
    std::size_t at = head.empty() ? std::string::npos : f.text.find(head, pos);
    if (at == std::string::npos) at = pos;
    found = at;
    pos = at + std::max<std::size_t>(1, head.size());
  }
  return fmt::format("{}:1:{}", f.source, CharColumns(f.text, found) + 1);
}

AtomVerdict EvaluateAtom(const Formula& f, std::size_t k, Ctx& c) {
  const Atom& atom = f.body.atoms[k];
  Atom shown = atom;
  shown.lhs = Substitute(atom.lhs, c.bound);
  shown.rhs = Substitute(atom.rhs, c.bound);
  AtomVerdict v;
  v.text = Print(shown);
  v.where = AtomWhere(f, k);
  Eval<Relation> r = Unchecked("empty atom");
  if (atom.IsRelational()) {
    if (atom.lhs.kind == TermKind::kCall) {
      r = RelationOf(atom.lhs.name, atom.lhs, c);
    } else {
      r = Unchecked(fmt::format("'{}' is not a predicate of the world state", Print(atom.lhs)));
    }
  } else {
    r = ComparisonOf(atom, c);
  }
  if (!r) {
    v.truth = Truth::kNotCheckable;
    v.detail = r.error().why;
    return v;
  }
  const bool holds = atom.negated ? !r->holds : r->holds;
  v.truth = holds ? Truth::kTrue : Truth::kFalse;
  v.detail = r->detail;
  return v;
}

// Evaluates the body under the current bindings (quantifiers from index q on).
Truth EvaluateFrom(const Formula& f, std::size_t q, Ctx& c, Verdict& out, std::string& first_false,
                   std::string& first_unchecked) {
  if (q == f.quantifiers.size()) {
    Truth all = Truth::kTrue;
    for (std::size_t k = 0; k < f.body.atoms.size(); ++k) {
      AtomVerdict v = EvaluateAtom(f, k, c);
      if (v.truth == Truth::kFalse) {
        all = Truth::kFalse;
        if (first_false.empty()) first_false = fmt::format("{} is false: {}", v.text, v.detail);
      } else if (v.truth == Truth::kNotCheckable) {
        if (all == Truth::kTrue) all = Truth::kNotCheckable;
        if (first_unchecked.empty()) {
          first_unchecked = fmt::format("{} is not checkable ({}): {}", v.text, v.where, v.detail);
        }
      }
      out.atoms.push_back(std::move(v));
    }
    return all;
  }
  const Quantifier& quant = f.quantifiers[q];
  auto members = ResolveSet(quant.set, *c.ec.state);
  if (!members) {
    if (first_unchecked.empty()) {
      first_unchecked = fmt::format("{} is not checkable ({}:1:1): {}", Print(quant.set), f.source,
                                    members.error().message);
    }
    return Truth::kNotCheckable;
  }
  bool any_true = false, any_unchecked = false, any_false = false;
  for (const std::string& m : *members) {
    if (quant.distinct) {
      bool taken = false;
      for (std::size_t k = 0; k < q; ++k) {
        auto it = c.bound.find(f.quantifiers[k].variable);
        taken |= it != c.bound.end() && it->second == m;
      }
      for (const auto& [role, object] : c.ec.roles) taken |= object == m;
      if (taken) continue;
    }
    auto saved = c.bound;
    c.bound[quant.variable] = m;
    const Truth t = EvaluateFrom(f, q + 1, c, out, first_false, first_unchecked);
    c.bound = std::move(saved);
    any_true |= t == Truth::kTrue;
    any_false |= t == Truth::kFalse;
    any_unchecked |= t == Truth::kNotCheckable;
  }
  if (quant.universal) {
    if (any_false) return Truth::kFalse;
    return any_unchecked ? Truth::kNotCheckable : Truth::kTrue;
  }
  if (any_true) return Truth::kTrue;
  if (any_unchecked) return Truth::kNotCheckable;
  if (first_false.empty()) first_false = fmt::format("{} is empty", Print(quant.set));
  return Truth::kFalse;
}

}  // namespace

std::string_view ToString(Truth truth) {
  switch (truth) {
    case Truth::kTrue:
      return "true";
    case Truth::kFalse:
      return "false";
    case Truth::kNotCheckable:
      return "not checkable";
  }
  return "?";
}

Result<Formula> ParseFormula(std::string_view text, std::string_view source) {
  Formula f;
  f.text = std::string(text);
  f.source = std::string(source);
  std::size_t i = SkipSpace(text, 0);
  for (;;) {
    bool universal = true;
    std::size_t n = MatchAny(text, i, {"∀", "forall"});
    if (n == 0) {
      n = MatchAny(text, i, {"∃", "exists"});
      universal = false;
    }
    if (n == 0) break;
    const std::size_t start = i;
    i = SkipSpace(text, i + n);
    std::size_t j = i;
    while (j < text.size() && IsIdentChar(text[j])) ++j;
    if (j == i)
      return std::unexpected(
          FormulaError(source, text, i, "expected a variable name after the quantifier"));
    Quantifier quant;
    quant.universal = universal;
    quant.variable = std::string(text.substr(i, j - i));
    i = SkipSpace(text, j);
    const std::size_t in = MatchAny(text, i, {"∈", "in"});
    if (in == 0) {
      return std::unexpected(FormulaError(
          source, text, i, fmt::format("expected '∈' or 'in' after '{}'", quant.variable)));
    }
    i = SkipSpace(text, i + in);
    int depth = 0;
    std::size_t colon = std::string_view::npos;
    for (std::size_t k = i; k < text.size(); ++k) {
      if (text[k] == '(' || text[k] == '[') ++depth;
      if (text[k] == ')' || text[k] == ']') --depth;
      if (text[k] == ':' && depth == 0) {
        colon = k;
        break;
      }
    }
    if (colon == std::string_view::npos) {
      return std::unexpected(
          FormulaError(source, text, start, "expected ':' after the quantified set"));
    }
    auto set = ParseTerm(text.substr(i, colon - i), source);
    if (!set) {
      return std::unexpected(
          FormulaError(source, text, i, fmt::format("bad set: {}", set.error().message)));
    }
    if (set->kind != TermKind::kCall) {
      return std::unexpected(
          FormulaError(source, text, i,
                       "a quantified set is blocks(COLOUR), bowls(COLOUR) or objects(CATEGORY)"));
    }
    quant.set = std::move(*set);
    f.quantifiers.push_back(std::move(quant));
    i = SkipSpace(text, colon + 1);
  }
  f.body_offset = static_cast<int>(i);
  if (i >= text.size()) return std::unexpected(FormulaError(source, text, i, "empty formula"));
  IFL_ASSIGN_OR_RETURN(
      f.body, ParseConstraint(text.substr(i), source, TextOrigin{1, CharColumns(text, i) + 1}));
  return f;
}

Result<std::vector<std::string>> ResolveSet(const Term& set, const WorldView& state) {
  if (set.kind != TermKind::kCall || set.args.size() > 1 ||
      (set.args.size() == 1 && set.args[0].kind != TermKind::kSymbol)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("'{}' is not an object set (blocks(COLOUR), bowls(COLOUR), "
                                 "objects(CATEGORY))",
                                 Print(set)));
  }
  const std::string head = FoldedName(set.name);
  const std::string arg = set.args.empty() ? "" : set.args[0].name;
  std::vector<std::string> out;
  for (const ObjectView& o : state.objects) {
    bool in = false;
    if (head == "blocks" || head == "bowls") {
      in = o.category == head.substr(0, head.size() - 1) && (arg.empty() || o.color == arg);
    } else if (head == "objects") {
      in = arg.empty() || o.category == arg || o.color == arg;
    } else {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("unknown object set '{}' (blocks, bowls, objects)", set.name));
    }
    if (in) out.push_back(o.name);
  }
  return out;
}

std::vector<std::string> UnboundRoles(const Formula& formula, const EvaluationContext& context) {
  std::vector<std::string> out;
  for (const std::string& r : Roles(formula.body)) {
    if (!context.roles.contains(r)) out.push_back(r);
  }
  return out;
}

Formula FormulaOf(const Constraint& constraint, std::string text, std::string source) {
  Formula f;
  f.body = constraint;
  f.text = std::move(text);
  f.source = std::move(source);
  return f;
}

Verdict Evaluate(const Formula& formula, const EvaluationContext& context) {
  IFL_CHECK(context.state != nullptr, "Evaluate needs a state");
  Ctx c{context, {}, {}};
  for (const auto& [role, object] : context.roles) c.bound[role] = object;
  Verdict out;
  std::string first_false, first_unchecked;
  const Formula* f = &formula;
  Formula quantified;
  if (context.quantify_unbound_roles) {
    const std::vector<std::string> unbound = UnboundRoles(formula, context);
    if (!unbound.empty()) {
      quantified = formula;
      for (const std::string& r : unbound) {
        quantified.quantifiers.push_back(
            Quantifier{true, r, Term::Call("objects", {}), /*distinct=*/true});
      }
      f = &quantified;
    }
  }
  out.truth = EvaluateFrom(*f, 0, c, out, first_false, first_unchecked);
  out.objects.assign(c.objects.begin(), c.objects.end());
  switch (out.truth) {
    case Truth::kTrue:
      out.reason = fmt::format("{} holds ({} atom{} evaluated)", formula.text, out.atoms.size(),
                               out.atoms.size() == 1 ? "" : "s");
      if (out.atoms.size() == 1)
        out.reason = fmt::format("{}: {}", out.atoms[0].text, out.atoms[0].detail);
      break;
    case Truth::kFalse:
      out.reason = first_false;
      break;
    case Truth::kNotCheckable:
      out.reason = first_unchecked;
      break;
  }
  return out;
}

Verdict EvaluateAll(const std::vector<Formula>& formulas, const EvaluationContext& context) {
  Verdict all;
  all.truth = Truth::kTrue;
  std::set<std::string> objects;
  std::vector<std::string> held;
  for (const Formula& f : formulas) {
    Verdict v = Evaluate(f, context);
    objects.insert(v.objects.begin(), v.objects.end());
    for (AtomVerdict& a : v.atoms) all.atoms.push_back(std::move(a));
    if (v.truth == Truth::kFalse) {
      if (all.truth != Truth::kFalse) all.reason = v.reason;
      all.truth = Truth::kFalse;
    } else if (v.truth == Truth::kNotCheckable && all.truth == Truth::kTrue) {
      all.truth = Truth::kNotCheckable;
      all.reason = v.reason;
    } else if (v.truth == Truth::kTrue) {
      held.push_back(v.reason);
    }
  }
  if (all.truth == Truth::kTrue) {
    all.reason =
        held.size() == 1 ? held[0] : fmt::format("all {} goal predicates hold", formulas.size());
  }
  all.objects.assign(objects.begin(), objects.end());
  return all;
}

}  // namespace ifl::constraints
