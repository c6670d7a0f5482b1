#include "constraints/printer.h"

#include <fmt/format.h>

namespace ifl::constraints {
namespace {

int Precedence(const Term& term) {
  if (term.kind != TermKind::kArithmetic) return 3;
  return (term.name == "+" || term.name == "-") ? 1 : 2;
}

void PrintTerm(const Term& term, const PrintOptions& options, std::string& out) {
  switch (term.kind) {
    case TermKind::kSymbol:
      out += term.name;
      return;
    case TermKind::kRole:
      out += '?';
      out += term.name;
      return;
    case TermKind::kNumber:
      out += fmt::format("{}", term.number);
      return;
    case TermKind::kCall:
      out += term.name;
      out += '(';
      for (std::size_t i = 0; i < term.args.size(); ++i) {
        if (i > 0) out += ", ";
        PrintTerm(term.args[i], options, out);
      }
      out += ')';
      return;
    case TermKind::kArithmetic: {
      const int p = Precedence(term);
      // Left-associative parse: parenthesise a left child of lower precedence and a right child
      // of lower or equal precedence, so the printed text parses back to the same tree.
      const bool left_parens = Precedence(term.args[0]) < p;
      const bool right_parens = Precedence(term.args[1]) <= p;
      if (left_parens) out += '(';
      PrintTerm(term.args[0], options, out);
      if (left_parens) out += ')';
      out += fmt::format(" {} ", term.name);
      if (right_parens) out += '(';
      PrintTerm(term.args[1], options, out);
      if (right_parens) out += ')';
      return;
    }
    case TermKind::kNegate: {
      const Term& operand = term.args[0];
      // "-0.5" would re-parse as the literal -0.5, so a negated number keeps its parentheses.
      const bool parens = operand.kind == TermKind::kArithmetic ||
                          operand.kind == TermKind::kNumber || operand.kind == TermKind::kNegate;
      out += '-';
      if (parens) out += '(';
      PrintTerm(operand, options, out);
      if (parens) out += ')';
      return;
    }
    case TermKind::kInterval:
      out += term.lower_open ? '(' : '[';
      PrintTerm(term.args[0], options, out);
      out += ", ";
      PrintTerm(term.args[1], options, out);
      out += term.upper_open ? ')' : ']';
      return;
  }
}

}  // namespace

std::string Print(const Term& term, const PrintOptions& options) {
  std::string out;
  PrintTerm(term, options, out);
  return out;
}

std::string Print(const Atom& atom, const PrintOptions& options) {
  std::string out;
  if (atom.negated) out += options.ascii ? "not " : "¬";
  PrintTerm(atom.lhs, options, out);
  if (atom.has_comparison) {
    out += ' ';
    out += options.ascii ? ToAscii(atom.op) : ToString(atom.op);
    out += ' ';
    PrintTerm(atom.rhs, options, out);
  }
  return out;
}

std::string Print(const Constraint& constraint, const PrintOptions& options) {
  std::string out;
  for (std::size_t i = 0; i < constraint.atoms.size(); ++i) {
    if (i > 0) out += options.ascii ? " and " : " ∧ ";
    out += Print(constraint.atoms[i], options);
  }
  return out;
}

}  // namespace ifl::constraints
