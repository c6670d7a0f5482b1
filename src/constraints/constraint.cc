#include "constraints/constraint.h"

#include <algorithm>
#include <utility>

namespace ifl::constraints {

Term Term::Symbol(std::string name) {
  Term t;
  t.kind = TermKind::kSymbol;
  t.name = std::move(name);
  return t;
}

Term Term::Role(std::string name) {
  Term t;
  t.kind = TermKind::kRole;
  t.name = std::move(name);
  return t;
}

Term Term::Number(double value) {
  Term t;
  t.kind = TermKind::kNumber;
  t.number = value;
  return t;
}

Term Term::Call(std::string name, std::vector<Term> args) {
  Term t;
  t.kind = TermKind::kCall;
  t.name = std::move(name);
  t.args = std::move(args);
  return t;
}

Term Term::Arithmetic(char op, Term lhs, Term rhs) {
  Term t;
  t.kind = TermKind::kArithmetic;
  t.name = std::string(1, op);
  t.args.push_back(std::move(lhs));
  t.args.push_back(std::move(rhs));
  return t;
}

Term Term::Negate(Term operand) {
  Term t;
  t.kind = TermKind::kNegate;
  t.args.push_back(std::move(operand));
  return t;
}

Term Term::Interval(Term lo, Term hi, bool lower_open, bool upper_open) {
  Term t;
  t.kind = TermKind::kInterval;
  t.args.push_back(std::move(lo));
  t.args.push_back(std::move(hi));
  t.lower_open = lower_open;
  t.upper_open = upper_open;
  return t;
}

std::string_view ToString(CompareOp op) {
  switch (op) {
    case CompareOp::kIn:
      return "∈";
    case CompareOp::kNotIn:
      return "∉";
    case CompareOp::kLess:
      return "<";
    case CompareOp::kLessEqual:
      return "≤";
    case CompareOp::kGreater:
      return ">";
    case CompareOp::kGreaterEqual:
      return "≥";
    case CompareOp::kEqual:
      return "=";
    case CompareOp::kNotEqual:
      return "≠";
  }
  return "?";
}

std::string_view ToAscii(CompareOp op) {
  switch (op) {
    case CompareOp::kIn:
      return "in";
    case CompareOp::kNotIn:
      return "not in";
    case CompareOp::kLess:
      return "<";
    case CompareOp::kLessEqual:
      return "<=";
    case CompareOp::kGreater:
      return ">";
    case CompareOp::kGreaterEqual:
      return ">=";
    case CompareOp::kEqual:
      return "=";
    case CompareOp::kNotEqual:
      return "!=";
  }
  return "?";
}

std::string_view Atom::HeadName() const {
  if (lhs.kind == TermKind::kCall || lhs.kind == TermKind::kSymbol) return lhs.name;
  return {};
}

namespace {

void Collect(const Term& term, TermKind kind, std::vector<std::string>& out) {
  if (term.kind == kind && std::find(out.begin(), out.end(), term.name) == out.end()) {
    out.push_back(term.name);
  }
  for (const Term& arg : term.args) Collect(arg, kind, out);
}

std::vector<std::string> CollectAll(const Constraint& constraint, TermKind kind) {
  std::vector<std::string> out;
  for (const Atom& atom : constraint.atoms) {
    Collect(atom.lhs, kind, out);
    if (atom.has_comparison) Collect(atom.rhs, kind, out);
  }
  return out;
}

}  // namespace

std::vector<std::string> Roles(const Constraint& constraint) {
  return CollectAll(constraint, TermKind::kRole);
}

std::vector<std::string> Symbols(const Constraint& constraint) {
  return CollectAll(constraint, TermKind::kSymbol);
}

}  // namespace ifl::constraints
