// The typed AST of a symbolic constraint (paper §3.3, eq. 4): a conjunction of atoms, each a
// relational predicate `ClearOf(gripper, object_5)` or a physical condition `f(Θ) ⊕ τ` such as
// `Distance(?block_bottom) ∈ [0, 0.04]`. Values compare structurally (parse(print(c)) == c).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ifl::constraints {

enum class TermKind {
  kSymbol,      // an entity or parameter name: gripper, object_5, offset_z, δ_safe
  kRole,        // a role variable: ?block_bottom (name holds "block_bottom")
  kNumber,      // 0.04, -0.01
  kCall,        // a function or predicate application: place(block_top), SupportArea(b)
  kArithmetic,  // name is "+", "-", "*" or "/"; args = {lhs, rhs}
  kNegate,      // unary minus; args = {operand}
  kInterval,    // [lo, hi] (or open ends with '(' / ')'); args = {lo, hi}
};

struct Term {
  TermKind kind = TermKind::kSymbol;
  std::string name;  // symbol/role/call name, or the arithmetic operator
  double number = 0.0;
  std::vector<Term> args;
  bool lower_open = false;  // intervals only
  bool upper_open = false;

  static Term Symbol(std::string name);
  static Term Role(std::string name);
  static Term Number(double value);
  static Term Call(std::string name, std::vector<Term> args);
  static Term Arithmetic(char op, Term lhs, Term rhs);
  static Term Negate(Term operand);
  static Term Interval(Term lo, Term hi, bool lower_open = false, bool upper_open = false);

  bool operator==(const Term&) const = default;
};

enum class CompareOp { kIn, kNotIn, kLess, kLessEqual, kGreater, kGreaterEqual, kEqual, kNotEqual };

// Canonical (Unicode where the paper uses it) and ASCII spellings: "∈"/"in", "≤"/"<=".
std::string_view ToString(CompareOp op);
std::string_view ToAscii(CompareOp op);

// One conjunct. Without `op` it is a relational predicate (usually a kCall; a bare kSymbol is a
// nullary proposition); with `op` it is a physical condition `lhs op rhs`.
struct Atom {
  bool negated = false;  // ¬ / not / !
  Term lhs;
  bool has_comparison = false;
  CompareOp op = CompareOp::kEqual;
  Term rhs;

  bool IsRelational() const { return !has_comparison; }
  // The predicate or function name the atom is about: "ClearOf" for ClearOf(a, b), "Distance"
  // for Distance(?x) ∈ [0, 0.04], "offset_z" for offset_z > 0.03; empty if none.
  std::string_view HeadName() const;

  bool operator==(const Atom&) const = default;
};

// φ := ∧ atoms.
struct Constraint {
  std::vector<Atom> atoms;

  bool operator==(const Constraint&) const = default;
};

// Every role variable (without '?') and entity symbol mentioned, in first-seen order.
std::vector<std::string> Roles(const Constraint& constraint);
std::vector<std::string> Symbols(const Constraint& constraint);

}  // namespace ifl::constraints
