// Parser for the paper's constraint notation into the AST of constraint.h.
//
// Accepts Unicode and ASCII spellings (∧/and/&&/&, ∈/in, ∉/not in, ≤/<=, ≥/>=, ≠/!=, ¬/not/!,
// LaTeX \in \wedge \leq ...), ',' or ';' between conjuncts, a trailing ';'. Unknown predicate
// names are kept. Errors are located: where = "<source>:<line>:<column>" (column in characters).
#pragma once

#include <string_view>

#include "constraints/constraint.h"
#include "core/error.h"

namespace ifl::constraints {

// Where `text` starts inside a larger text (a reply line), so error positions refer to that.
struct TextOrigin {
  int line = 1;
  int column = 1;
};

Result<Constraint> ParseConstraint(std::string_view text, std::string_view source = "constraint",
                                   TextOrigin origin = {});

// A single term (`Distance(?a, b)`, `[0, 0.04]`, `2*block_size`), the whole text.
Result<Term> ParseTerm(std::string_view text, std::string_view source = "term");

}  // namespace ifl::constraints
