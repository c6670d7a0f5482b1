#include "constraints/parameter_bounds.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

#include "constraints/printer.h"

namespace ifl::constraints {

namespace {

std::optional<double> Constant(const Term& t) {
  switch (t.kind) {
    case TermKind::kNumber:
      return t.number;
    case TermKind::kNegate: {
      auto v = Constant(t.args[0]);
      if (!v) return std::nullopt;
      return -*v;
    }
    case TermKind::kArithmetic: {
      auto a = Constant(t.args[0]), b = Constant(t.args[1]);
      if (!a || !b) return std::nullopt;
      if (t.name == "+") return *a + *b;
      if (t.name == "-") return *a - *b;
      if (t.name == "*") return *a * *b;
      if (*b == 0.0) return std::nullopt;
      return *a / *b;
    }
    default:
      return std::nullopt;
  }
}

std::optional<std::string> ParameterOf(const Term& t, const std::vector<std::string>& names) {
  if (t.kind != TermKind::kSymbol && t.kind != TermKind::kCall) return std::nullopt;
  if (std::find(names.begin(), names.end(), t.name) == names.end()) return std::nullopt;
  return t.name;
}

CompareOp Mirror(CompareOp op) {
  switch (op) {
    case CompareOp::kLess:
      return CompareOp::kGreater;
    case CompareOp::kLessEqual:
      return CompareOp::kGreaterEqual;
    case CompareOp::kGreater:
      return CompareOp::kLess;
    case CompareOp::kGreaterEqual:
      return CompareOp::kLessEqual;
    default:
      return op;
  }
}

}  // namespace

std::vector<ParameterBound> ParameterBounds(const Formula& formula,
                                            const std::vector<std::string>& parameters) {
  std::vector<ParameterBound> out;
  for (std::size_t k = 0; k < formula.body.atoms.size(); ++k) {
    const Atom& atom = formula.body.atoms[k];
    if (atom.negated || !atom.has_comparison) continue;
    std::optional<std::string> p = ParameterOf(atom.lhs, parameters);
    CompareOp op = atom.op;
    const Term* other = &atom.rhs;
    if (!p && atom.op != CompareOp::kIn && atom.op != CompareOp::kNotIn) {
      p = ParameterOf(atom.rhs, parameters);
      op = Mirror(atom.op);
      other = &atom.lhs;
    }
    if (!p) continue;
    ParameterBound b;
    b.parameter = *p;
    b.atom = k;
    b.text = Print(atom);
    // Locate the atom's head the way the evaluator does: its first occurrence after the prefix.
    const std::size_t at = formula.text.find(*p, static_cast<std::size_t>(formula.body_offset));
    std::size_t col = 0;
    for (std::size_t i = 0; i < std::min(at, formula.text.size()); ++i) {
      if ((static_cast<unsigned char>(formula.text[i]) & 0xC0) != 0x80) ++col;
    }
    b.where = fmt::format("{}:1:{}", formula.source, col + 1);
    if (op == CompareOp::kIn) {
      if (other->kind != TermKind::kInterval) continue;
      auto lo = Constant(other->args[0]), hi = Constant(other->args[1]);
      if (!lo || !hi) continue;
      b.lo = *lo;
      b.hi = *hi;
      b.lower_open = other->lower_open;
      b.upper_open = other->upper_open;
    } else {
      auto v = Constant(*other);
      if (!v) continue;
      switch (op) {
        case CompareOp::kLess:
        case CompareOp::kLessEqual:
          b.hi = *v;
          b.upper_open = op == CompareOp::kLess;
          break;
        case CompareOp::kGreater:
        case CompareOp::kGreaterEqual:
          b.lo = *v;
          b.lower_open = op == CompareOp::kGreater;
          break;
        case CompareOp::kEqual:
          b.lo = b.hi = *v;
          break;
        default:
          continue;
      }
    }
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace ifl::constraints
