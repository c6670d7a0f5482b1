// Prints a constraint AST as normalised text. Output re-parses to the same AST, and printing
// that again gives the same text. Unicode operators by default (∧ ∈ ≤), ASCII on request.
#pragma once

#include <string>

#include "constraints/constraint.h"

namespace ifl::constraints {

struct PrintOptions {
  bool ascii = false;  // "and", "in", "<=" instead of "∧", "∈", "≤"
};

std::string Print(const Constraint& constraint, const PrintOptions& options = {});
std::string Print(const Atom& atom, const PrintOptions& options = {});
std::string Print(const Term& term, const PrintOptions& options = {});

}  // namespace ifl::constraints
