// The known predicate and function vocabulary of the constraint language, by category (paper
// §3.3 and B.2.2: spatial safety, placement feasibility, geometric parameters, temporal logic,
// affordances, plus plain spatial relations), with arity hints and a one-line meaning. Used to
// render the prompt section listing predicates and to classify parsed constraints for statistics.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "constraints/constraint.h"

namespace ifl::constraints {

enum class Category {
  kSpatialRelation,       // On, Inside, Contact: how objects are arranged
  kSpatialSafety,         // ClearOf, ProximitySafe, PathClear, CollisionFree
  kPlacementFeasibility,  // PlacementFeasible, StableOn, Aligned, WithinBounds
  kGeometricParameter,    // Distance, Offset, CenterOfMass, thresholds on parameters
  kTemporalLogic,         // Before, Order, Precondition
  kAffordance,            // Graspable, Reachable, Occludes
  kUnknown,               // a name outside the vocabulary (kept, not rejected)
};

std::string_view ToString(Category category);
std::span<const Category> AllCategories();  // every category except kUnknown, in order

struct PredicateInfo {
  std::string_view name;
  Category category;
  int min_arity;
  int max_arity;     // -1: any number
  bool is_function;  // a physical function used inside comparisons (Distance, SupportArea)
  std::string_view meaning;
};

// All entries, grouped by category in AllCategories() order.
std::span<const PredicateInfo> Vocabulary();

// Looks a name up ignoring case and '_' ("clear_of" finds ClearOf; "Dist" is its own entry).
const PredicateInfo* FindPredicate(std::string_view name);

// The vocabulary as prompt text: one block per category, one line per name with its signature
// and meaning, e.g. "- ClearOf(a, b): nothing of b is within the safety margin of a".
std::string RenderVocabularyForPrompt();

// Classification of one atom of a parsed constraint.
struct AtomClass {
  std::size_t atom_index = 0;
  Category category = Category::kUnknown;
  bool relational = true;  // R(e_a, e_b) vs a physical condition f(Θ) ⊕ τ
  std::string head;        // the name that decided the category ("" for a bare parameter)
  std::optional<std::string> arity_warning;  // set when the arity is outside the hint
};

std::vector<AtomClass> Classify(const Constraint& constraint);

// The distinct categories of a constraint, in AllCategories() order (kUnknown last if present).
std::vector<Category> Categories(const Constraint& constraint);

}  // namespace ifl::constraints
