#include "constraints/vocabulary.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>

namespace ifl::constraints {
namespace {

using enum Category;

// Names come from the paper (§3.3, A.2.3, Table 8) and the official prompts' suggestions.
constexpr PredicateInfo kVocabulary[] = {
    // spatial relations
    {"On", kSpatialRelation, 2, 2, false, "a rests on b (support and contact)"},
    {"OnTop", kSpatialRelation, 2, 2, false, "a is the topmost object resting on b"},
    {"Inside", kSpatialRelation, 2, 2, false, "a lies within the container or region b"},
    {"Contact", kSpatialRelation, 2, 2, false, "a touches b"},
    {"Above", kSpatialRelation, 2, 2, false, "a is higher than b and overlaps it in x-y"},
    {"Below", kSpatialRelation, 2, 2, false, "a is lower than b and overlaps it in x-y"},
    {"Adjacent", kSpatialRelation, 2, 2, false, "a is next to b without touching"},
    {"NotStacked", kSpatialRelation, 2, 2, false, "a is not stacked on or under b"},
    {"CloseTogether", kSpatialRelation, 1, -1, false,
     "the objects (or the members of a role) are close to each other"},
    // spatial safety
    {"ClearOf", kSpatialSafety, 2, 2, false, "nothing of b is within the safety margin of a"},
    {"ProximitySafe", kSpatialSafety, 1, 2, false,
     "a keeps a safe distance from b (or from all neighbours)"},
    {"PathClear", kSpatialSafety, 1, 2, false, "the motion of a (towards b) is free of obstacles"},
    {"CollisionFree", kSpatialSafety, 1, 2, false, "a does not collide (with b)"},
    // placement feasibility
    {"PlacementFeasible", kPlacementFeasibility, 1, 3, false,
     "a can be placed at or on b (within an optional tolerance)"},
    {"StableOn", kPlacementFeasibility, 2, 2, false, "a stays at rest when placed on b"},
    {"Aligned", kPlacementFeasibility, 1, 2, false, "a is aligned (with b) along the plan's axis"},
    {"AlignedForStacking", kPlacementFeasibility, 2, 2, false,
     "a is centred over b closely enough to be stacked on it"},
    {"Alignment", kPlacementFeasibility, 1, 2, false, "the objects of a role lie on one line"},
    {"WithinBounds", kPlacementFeasibility, 1, 3, false,
     "a lies within the region around b of the given size"},
    {"WithinDistance", kPlacementFeasibility, 2, 3, false, "a lies within the given distance of b"},
    {"ClearSurface", kPlacementFeasibility, 1, 1, false, "the top of a is free to place on"},
    {"ForceStable", kPlacementFeasibility, 1, 2, false,
     "the contact forces on a keep it at rest (on b)"},
    // geometric parameters: physical functions compared with thresholds
    {"Distance", kGeometricParameter, 1, 2, true,
     "distance between a and b, or between the members of a role"},
    {"Dist", kGeometricParameter, 1, 2, true, "distance between a and b"},
    {"Offset", kGeometricParameter, 1, 2, true, "placement offset of a (relative to b)"},
    {"CenterOfMass", kGeometricParameter, 1, 1, true, "centre of mass of a (a point)"},
    {"SupportArea", kGeometricParameter, 1, 1, true, "the supporting top area of a (a region)"},
    {"COMDeviation", kGeometricParameter, 1, 1, true,
     "horizontal offset of a's centre of mass from its support"},
    {"SupportOverlap", kGeometricParameter, 2, 2, true,
     "fraction of a's footprint supported by b, in [0, 1]"},
    {"Clearance", kGeometricParameter, 2, 2, true, "free gap between a and b"},
    {"Height", kGeometricParameter, 1, 1, true, "height of a's top above the table"},
    // temporal logic
    {"Before", kTemporalLogic, 2, 2, false, "action a happens before action b"},
    {"After", kTemporalLogic, 2, 2, false, "action a happens after action b"},
    {"Order", kTemporalLogic, 2, -1, false, "the actions happen in the given order"},
    {"Precondition", kTemporalLogic, 2, 2, false, "a must hold before action b starts"},
    // affordances
    {"Graspable", kAffordance, 1, 2, false, "the object can be grasped (with the given grasp)"},
    {"GraspFeasible", kAffordance, 1, 2, false, "the grasp is feasible for the object pose"},
    {"Reachable", kAffordance, 1, 2, false, "the robot can reach a (with the gripper b)"},
    {"Occludes", kAffordance, 2, 2, false, "a blocks access to b"},
    {"Affords", kAffordance, 2, 2, false, "object a affords the action b"},
};

constexpr std::array kCategories = {kSpatialRelation,    kSpatialSafety, kPlacementFeasibility,
                                    kGeometricParameter, kTemporalLogic, kAffordance};

std::string Key(std::string_view name) {
  std::string out;
  for (char c : name) {
    if (c == '_') continue;
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

std::string Signature(const PredicateInfo& info) {
  static constexpr std::string_view kLetters[] = {"a", "b", "c"};
  std::string args;
  const int shown = info.max_arity < 0 ? info.min_arity : info.max_arity;
  for (int i = 0; i < shown && i < 3; ++i) {
    if (i == info.min_arity && info.max_arity > info.min_arity) args += "[";
    if (i > 0) args += ", ";
    args += kLetters[i];
  }
  if (info.max_arity > info.min_arity) args += "]";
  if (info.max_arity < 0) args += ", ...";
  return fmt::format("{}({})", info.name, args);
}

}  // namespace

std::string_view ToString(Category category) {
  switch (category) {
    case kSpatialRelation:
      return "spatial relation";
    case kSpatialSafety:
      return "spatial safety";
    case kPlacementFeasibility:
      return "placement feasibility";
    case kGeometricParameter:
      return "geometric parameter";
    case kTemporalLogic:
      return "temporal logic";
    case kAffordance:
      return "affordance";
    case kUnknown:
      return "unknown";
  }
  return "unknown";
}

std::span<const Category> AllCategories() { return kCategories; }

std::span<const PredicateInfo> Vocabulary() { return kVocabulary; }

const PredicateInfo* FindPredicate(std::string_view name) {
  const std::string key = Key(name);
  for (const PredicateInfo& info : kVocabulary) {
    if (Key(info.name) == key) return &info;
  }
  return nullptr;
}

std::string RenderVocabularyForPrompt() {
  std::string out =
      "A constraint is a conjunction (joined with ∧) of relational predicates R(a, b) and "
      "physical conditions f(args) ⊕ threshold, where ⊕ is one of ∈ < ≤ > ≥ = ≠. Arguments are "
      "object names (object_5, gripper), roles (?target, ?neighbor, ?surface), numbers or "
      "arithmetic (2*block_size). Intervals are written [lo, hi]. Other predicate names are "
      "allowed when none of these fits.\n";
  for (Category category : kCategories) {
    out += fmt::format("\n{}:\n", ToString(category));
    for (const PredicateInfo& info : kVocabulary) {
      if (info.category != category) continue;
      out += fmt::format("- {}{}: {}\n", Signature(info), info.is_function ? " (function)" : "",
                         info.meaning);
    }
  }
  out +=
      "\nExamples: ClearOf(gripper, object_5) ∧ ClearOf(gripper, object_6); "
      "Distance(?block_bottom) ∈ [0, 0.04]; CenterOfMass(?top) ∈ SupportArea(?bottom); "
      "offset_z > 0.03\n";
  return out;
}

std::vector<AtomClass> Classify(const Constraint& constraint) {
  std::vector<AtomClass> out;
  for (std::size_t i = 0; i < constraint.atoms.size(); ++i) {
    const Atom& atom = constraint.atoms[i];
    AtomClass c;
    c.atom_index = i;
    c.relational = atom.IsRelational();
    c.head = std::string(atom.HeadName());
    const PredicateInfo* info = c.head.empty() ? nullptr : FindPredicate(c.head);
    if (info != nullptr) {
      c.category = info->category;
      if (atom.lhs.kind == TermKind::kCall) {
        const int n = static_cast<int>(atom.lhs.args.size());
        if (n < info->min_arity || (info->max_arity >= 0 && n > info->max_arity)) {
          c.arity_warning = fmt::format(
              "{} takes {} argument(s), got {}", info->name,
              info->max_arity == info->min_arity ? fmt::format("{}", info->min_arity)
              : info->max_arity < 0              ? fmt::format("at least {}", info->min_arity)
                                    : fmt::format("{} to {}", info->min_arity, info->max_arity),
              n);
        }
      }
    } else if (atom.has_comparison) {
      // every physical threshold condition f(Θ) ⊕ τ bounds a geometric parameter
      c.category = kGeometricParameter;
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Category> Categories(const Constraint& constraint) {
  const std::vector<AtomClass> classes = Classify(constraint);
  std::vector<Category> out;
  for (Category category : kCategories) {
    if (std::any_of(classes.begin(), classes.end(),
                    [&](const AtomClass& c) { return c.category == category; })) {
      out.push_back(category);
    }
  }
  if (std::any_of(classes.begin(), classes.end(),
                  [](const AtomClass& c) { return c.category == kUnknown; })) {
    out.push_back(kUnknown);
  }
  return out;
}

}  // namespace ifl::constraints
