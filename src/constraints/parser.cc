#include "constraints/parser.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ifl::constraints {
namespace {

enum class Tok {
  kIdent,
  kRole,
  kNumber,
  kLParen,
  kRParen,
  kLBracket,
  kRBracket,
  kComma,
  kSemicolon,
  kAnd,
  kOr,
  kNot,
  kCompare,
  kPlus,
  kMinus,
  kStar,
  kSlash,
  kEnd,
  kInvalid,
};

struct Token {
  Tok kind = Tok::kEnd;
  std::size_t offset = 0;  // byte offset in the text
  std::size_t length = 0;
  std::string text;  // identifier/role name, or the spelling as written
  double number = 0.0;
  CompareOp op = CompareOp::kEqual;
};

bool IsIdentStart(unsigned char c) { return std::isalpha(c) != 0 || c == '_' || c >= 0x80; }
bool IsIdentChar(unsigned char c) { return std::isalnum(c) != 0 || c == '_' || c >= 0x80; }

// Multi-byte operator characters, matched before identifiers (whose UTF-8 bytes are >= 0x80).
struct Symbol {
  std::string_view spelling;
  Tok kind;
  CompareOp op;
};
constexpr Symbol kSymbols[] = {
    {"∧", Tok::kAnd, CompareOp::kEqual},
    {"⋀", Tok::kAnd, CompareOp::kEqual},
    {"∨", Tok::kOr, CompareOp::kEqual},
    {"¬", Tok::kNot, CompareOp::kEqual},
    {"∈", Tok::kCompare, CompareOp::kIn},
    {"∉", Tok::kCompare, CompareOp::kNotIn},
    {"≤", Tok::kCompare, CompareOp::kLessEqual},
    {"≥", Tok::kCompare, CompareOp::kGreaterEqual},
    {"≠", Tok::kCompare, CompareOp::kNotEqual},
    {"&&", Tok::kAnd, CompareOp::kEqual},
    {"||", Tok::kOr, CompareOp::kEqual},
    {"<=", Tok::kCompare, CompareOp::kLessEqual},
    {">=", Tok::kCompare, CompareOp::kGreaterEqual},
    {"!=", Tok::kCompare, CompareOp::kNotEqual},
    {"==", Tok::kCompare, CompareOp::kEqual},
    {"=", Tok::kCompare, CompareOp::kEqual},
    {"<", Tok::kCompare, CompareOp::kLess},
    {">", Tok::kCompare, CompareOp::kGreater},
    {"&", Tok::kAnd, CompareOp::kEqual},
    {"|", Tok::kOr, CompareOp::kEqual},
    {"!", Tok::kNot, CompareOp::kEqual},
    {"−", Tok::kMinus, CompareOp::kEqual},
    {"×", Tok::kStar, CompareOp::kEqual},
    {"·", Tok::kStar, CompareOp::kEqual},
};

// LaTeX commands a model may write inside `$...$`.
struct Command {
  std::string_view name;
  Tok kind;
  CompareOp op;
};
constexpr Command kCommands[] = {
    {"in", Tok::kCompare, CompareOp::kIn},
    {"notin", Tok::kCompare, CompareOp::kNotIn},
    {"leq", Tok::kCompare, CompareOp::kLessEqual},
    {"le", Tok::kCompare, CompareOp::kLessEqual},
    {"geq", Tok::kCompare, CompareOp::kGreaterEqual},
    {"ge", Tok::kCompare, CompareOp::kGreaterEqual},
    {"neq", Tok::kCompare, CompareOp::kNotEqual},
    {"ne", Tok::kCompare, CompareOp::kNotEqual},
    {"wedge", Tok::kAnd, CompareOp::kEqual},
    {"land", Tok::kAnd, CompareOp::kEqual},
    {"lor", Tok::kOr, CompareOp::kEqual},
    {"vee", Tok::kOr, CompareOp::kEqual},
    {"neg", Tok::kNot, CompareOp::kEqual},
    {"lnot", Tok::kNot, CompareOp::kEqual},
    {"cdot", Tok::kStar, CompareOp::kEqual},
    {"times", Tok::kStar, CompareOp::kEqual},
};

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}

  std::vector<Token> Run() {
    std::vector<Token> tokens;
    while (true) {
      Token t = Next();
      tokens.push_back(t);
      if (t.kind == Tok::kEnd || t.kind == Tok::kInvalid) break;
    }
    return tokens;
  }

 private:
  Token Make(Tok kind, std::size_t start, std::string text = {}) {
    Token t;
    t.kind = kind;
    t.offset = start;
    t.length = pos_ - start;
    t.text = text.empty() ? std::string(text_.substr(start, pos_ - start)) : std::move(text);
    return t;
  }

  // An identifier: letters, digits, '_', non-ASCII letters, inner '.', and `_{...}` subscripts.
  std::string ScanIdent() {
    const std::size_t start = pos_;
    while (pos_ < text_.size()) {
      const auto c = static_cast<unsigned char>(text_[pos_]);
      if (c >= 0x80 && StartsOperator()) break;
      if (IsIdentChar(c)) {
        ++pos_;
      } else if (c == '.' && pos_ + 1 < text_.size() &&
                 (std::isalpha(static_cast<unsigned char>(text_[pos_ + 1])) != 0 ||
                  text_[pos_ + 1] == '_')) {
        ++pos_;
      } else if (c == '{' && pos_ > start && text_[pos_ - 1] == '_') {
        // a LaTeX-style subscript of plain name characters: δ_{safe}
        std::size_t close = pos_ + 1;
        while (
            close < text_.size() && text_[close] != '}' &&
            (std::isalnum(static_cast<unsigned char>(text_[close])) != 0 || text_[close] == '_')) {
          ++close;
        }
        if (close >= text_.size() || text_[close] != '}') break;
        pos_ = close + 1;
      } else {
        break;
      }
    }
    return std::string(text_.substr(start, pos_ - start));
  }

  bool StartsOperator() const {
    for (const Symbol& s : kSymbols) {
      if (static_cast<unsigned char>(s.spelling[0]) >= 0x80 &&
          text_.substr(pos_).starts_with(s.spelling)) {
        return true;
      }
    }
    return false;
  }

  Token Next() {
    // Skip whitespace, including UTF-8 no-break space.
    while (pos_ < text_.size()) {
      const auto c = static_cast<unsigned char>(text_[pos_]);
      if (std::isspace(c) != 0) {
        ++pos_;
      } else if (text_.substr(pos_).starts_with("\xc2\xa0")) {
        pos_ += 2;
      } else {
        break;
      }
    }
    const std::size_t start = pos_;
    if (pos_ >= text_.size()) return Make(Tok::kEnd, start, "end of input");
    const auto c = static_cast<unsigned char>(text_[pos_]);
    switch (c) {
      case '(':
        ++pos_;
        return Make(Tok::kLParen, start);
      case ')':
        ++pos_;
        return Make(Tok::kRParen, start);
      case '[':
        ++pos_;
        return Make(Tok::kLBracket, start);
      case ']':
        ++pos_;
        return Make(Tok::kRBracket, start);
      case ',':
        ++pos_;
        return Make(Tok::kComma, start);
      case ';':
        ++pos_;
        return Make(Tok::kSemicolon, start);
      case '+':
        ++pos_;
        return Make(Tok::kPlus, start);
      case '-':
        ++pos_;
        return Make(Tok::kMinus, start);
      case '*':
        ++pos_;
        return Make(Tok::kStar, start);
      case '/':
        ++pos_;
        return Make(Tok::kSlash, start);
      default:
        break;
    }
    if (std::isdigit(c) != 0 || (c == '.' && pos_ + 1 < text_.size() &&
                                 std::isdigit(static_cast<unsigned char>(text_[pos_ + 1])) != 0)) {
      return ScanNumber(start);
    }
    if (c == '?') {
      ++pos_;
      if (pos_ >= text_.size() || !IsIdentStart(static_cast<unsigned char>(text_[pos_])) ||
          StartsOperator()) {
        return Make(Tok::kInvalid, start, "'?' not followed by a role name");
      }
      Token t = Make(Tok::kRole, start);
      t.text = ScanIdent();
      t.length = pos_ - start;
      return t;
    }
    if (c == '\\') {
      ++pos_;
      const std::size_t name_start = pos_;
      while (pos_ < text_.size() && std::isalpha(static_cast<unsigned char>(text_[pos_])) != 0) {
        ++pos_;
      }
      const std::string_view name = text_.substr(name_start, pos_ - name_start);
      for (const Command& cmd : kCommands) {
        if (cmd.name == name) {
          Token t = Make(cmd.kind, start);
          t.op = cmd.op;
          return t;
        }
      }
      return Make(Tok::kInvalid, start, fmt::format("unknown command '\\{}'", name));
    }
    for (const Symbol& s : kSymbols) {
      if (text_.substr(pos_).starts_with(s.spelling)) {
        pos_ += s.spelling.size();
        Token t = Make(s.kind, start);
        t.op = s.op;
        return t;
      }
    }
    if (IsIdentStart(c)) {
      std::string ident = ScanIdent();
      const std::string lower = Lower(ident);
      if (lower == "and") return Make(Tok::kAnd, start, ident);
      if (lower == "or") return Make(Tok::kOr, start, ident);
      if (lower == "in") {
        Token t = Make(Tok::kCompare, start, ident);
        t.op = CompareOp::kIn;
        return t;
      }
      if (lower == "not") {
        // "not in" is one operator; a lone "not" negates the atom.
        std::size_t look = pos_;
        while (look < text_.size() && std::isspace(static_cast<unsigned char>(text_[look])) != 0) {
          ++look;
        }
        if (Lower(text_.substr(look, 2)) == "in" &&
            (look + 2 >= text_.size() ||
             !IsIdentChar(static_cast<unsigned char>(text_[look + 2])))) {
          pos_ = look + 2;
          Token t = Make(Tok::kCompare, start);
          t.op = CompareOp::kNotIn;
          return t;
        }
        return Make(Tok::kNot, start, ident);
      }
      return Make(Tok::kIdent, start, std::move(ident));
    }
    // One whole UTF-8 character for the message.
    std::size_t len = 1;
    if (c >= 0xC0) len = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : 2;
    pos_ = std::min(text_.size(), pos_ + len);
    return Make(Tok::kInvalid, start,
                fmt::format("unexpected character '{}'", text_.substr(start, pos_ - start)));
  }

  Token ScanNumber(std::size_t start) {
    while (pos_ < text_.size() &&
           (std::isdigit(static_cast<unsigned char>(text_[pos_])) != 0 || text_[pos_] == '.')) {
      ++pos_;
    }
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      std::size_t look = pos_ + 1;
      if (look < text_.size() && (text_[look] == '+' || text_[look] == '-')) ++look;
      if (look < text_.size() && std::isdigit(static_cast<unsigned char>(text_[look])) != 0) {
        pos_ = look;
        while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_])) != 0) {
          ++pos_;
        }
      }
    }
    const std::string spelling(text_.substr(start, pos_ - start));
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(spelling.c_str(), &end);
    if (end != spelling.c_str() + spelling.size()) {
      return Make(Tok::kInvalid, start, fmt::format("malformed number '{}'", spelling));
    }
    if (errno == ERANGE || !std::isfinite(value)) {
      return Make(Tok::kInvalid, start, fmt::format("number '{}' is out of range", spelling));
    }
    Token t = Make(Tok::kNumber, start);
    t.number = value;
    return t;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

std::string Describe(const Token& t) {
  switch (t.kind) {
    case Tok::kEnd:
      return "end of input";
    case Tok::kIdent:
      return fmt::format("name '{}'", t.text);
    case Tok::kRole:
      return fmt::format("role '?{}'", t.text);
    case Tok::kNumber:
      return fmt::format("number {}", t.text);
    case Tok::kInvalid:
      return t.text;
    default:
      return fmt::format("'{}'", t.text);
  }
}

class Parser {
 public:
  Parser(std::string_view text, std::string_view source, TextOrigin origin = {})
      : text_(text), source_(source), origin_(origin), tokens_(Lexer(text).Run()) {}

  Result<Constraint> ParseConstraint() {
    Constraint c;
    SkipOptionalSeparators(/*leading=*/true);
    if (Peek().kind == Tok::kEnd) {
      return Fail(Peek(),
                  "expected a predicate such as On(?a, ?b) or a comparison such as "
                  "offset_z > 0.03, found end of input (the constraint is empty)");
    }
    while (true) {
      IFL_ASSIGN_OR_RETURN(Atom atom, ParseAtom());
      c.atoms.push_back(std::move(atom));
      const Token& t = Peek();
      if (t.kind == Tok::kEnd) break;
      if (t.kind == Tok::kAnd) {
        const Token sep = Take();
        while (Peek().kind == Tok::kAnd) Take();
        if (Peek().kind == Tok::kEnd) {
          return Fail(Peek(), fmt::format("expected a predicate or comparison after '{}', found "
                                          "end of input",
                                          sep.text));
        }
        continue;
      }
      if (t.kind == Tok::kComma || t.kind == Tok::kSemicolon) {
        while (Peek().kind == Tok::kComma || Peek().kind == Tok::kSemicolon ||
               Peek().kind == Tok::kAnd) {
          Take();
        }
        if (Peek().kind == Tok::kEnd) break;  // "StableOn(a, b);" ends the list
        continue;
      }
      if (t.kind == Tok::kOr) {
        return Fail(t, fmt::format("disjunction '{}' is not supported: a constraint is a "
                                   "conjunction; split alternatives into separate constraints",
                                   t.text));
      }
      if (t.kind == Tok::kCompare && c.atoms.back().has_comparison) {
        return Fail(t,
                    "expected '∧' between conditions, found a second comparison "
                    "(write a ∈ [lo, hi] or two conditions joined by '∧')");
      }
      return Fail(t, fmt::format("expected '∧', ',' or ';' between conditions, or end of input, "
                                 "found {}",
                                 Describe(t)));
    }
    return c;
  }

  Result<Term> ParseWholeTerm() {
    IFL_ASSIGN_OR_RETURN(Term term, ParseExpr());
    if (Peek().kind != Tok::kEnd) {
      return Fail(Peek(), fmt::format("expected end of input, found {}", Describe(Peek())));
    }
    return term;
  }

 private:
  const Token& Peek() const { return tokens_[index_]; }
  Token Take() {
    const Token& t = tokens_[index_];
    if (index_ + 1 < tokens_.size()) ++index_;
    return t;
  }

  void SkipOptionalSeparators(bool /*leading*/) {
    while (Peek().kind == Tok::kSemicolon || Peek().kind == Tok::kComma) Take();
  }

  std::unexpected<Error> Fail(const Token& at, std::string message) const {
    // line and column (in characters, 1-based) of the token
    int line = origin_.line;
    int column = origin_.column;
    for (std::size_t i = 0; i < at.offset && i < text_.size(); ++i) {
      const auto c = static_cast<unsigned char>(text_[i]);
      if (c == '\n') {
        ++line;
        column = 1;
      } else if ((c & 0xC0) != 0x80) {
        ++column;
      }
    }
    if (at.kind == Tok::kInvalid) message = fmt::format("{} (not part of the notation)", message);
    return MakeError(ErrorCode::kParse, std::move(message),
                     fmt::format("{}:{}:{}", source_, line, column));
  }

  Result<Atom> ParseAtom() {
    Atom atom;
    while (Peek().kind == Tok::kNot) {
      Take();
      atom.negated = !atom.negated;
    }
    const Token start = Peek();
    IFL_ASSIGN_OR_RETURN(atom.lhs, ParseExpr());
    if (Peek().kind == Tok::kCompare) {
      atom.has_comparison = true;
      atom.op = Take().op;
      IFL_ASSIGN_OR_RETURN(atom.rhs, ParseExpr());
      if (atom.rhs.kind == TermKind::kInterval && atom.op != CompareOp::kIn &&
          atom.op != CompareOp::kNotIn) {
        return Fail(start, fmt::format("an interval can only follow '∈' or '∉', not '{}'",
                                       ToString(atom.op)));
      }
      return atom;
    }
    if (atom.lhs.kind != TermKind::kCall && atom.lhs.kind != TermKind::kSymbol) {
      return Fail(Peek(), fmt::format("expected a comparison operator (∈, <, ≤, >, ≥, =, ≠) "
                                      "after {}, found {}",
                                      start.kind == Tok::kNumber ? "a number" : "this term",
                                      Describe(Peek())));
    }
    return atom;
  }

  static int Precedence(Tok kind) {
    switch (kind) {
      case Tok::kPlus:
      case Tok::kMinus:
        return 1;
      case Tok::kStar:
      case Tok::kSlash:
        return 2;
      default:
        return 0;
    }
  }

  static char OpChar(Tok kind) {
    switch (kind) {
      case Tok::kPlus:
        return '+';
      case Tok::kMinus:
        return '-';
      case Tok::kStar:
        return '*';
      default:
        return '/';
    }
  }

  Result<Term> ParseExpr(int min_precedence = 1) {
    if (++depth_ > kMaxDepth) return Fail(Peek(), "expression nested too deeply");
    IFL_ASSIGN_OR_RETURN(Term lhs, ParseUnary());
    while (Precedence(Peek().kind) >= min_precedence) {
      const Tok op = Take().kind;
      IFL_ASSIGN_OR_RETURN(Term rhs, ParseExpr(Precedence(op) + 1));
      lhs = Term::Arithmetic(OpChar(op), std::move(lhs), std::move(rhs));
    }
    --depth_;
    return lhs;
  }

  Result<Term> ParseUnary() {
    if (Peek().kind == Tok::kMinus) {
      Take();
      if (++depth_ > kMaxDepth) return Fail(Peek(), "expression nested too deeply");
      if (Peek().kind == Tok::kNumber) {
        --depth_;
        return Term::Number(-Take().number);
      }
      IFL_ASSIGN_OR_RETURN(Term operand, ParseUnary());
      --depth_;
      return Term::Negate(std::move(operand));
    }
    if (Peek().kind == Tok::kPlus) Take();
    return ParsePrimary();
  }

  Result<Term> ParsePrimary() {
    const Token t = Peek();
    switch (t.kind) {
      case Tok::kNumber:
        Take();
        return Term::Number(t.number);
      case Tok::kRole:
        Take();
        return Term::Role(t.text);
      case Tok::kIdent: {
        Take();
        if (Peek().kind != Tok::kLParen) return Term::Symbol(t.text);
        Take();
        std::vector<Term> args;
        if (Peek().kind == Tok::kRParen) {
          Take();
          return Term::Call(t.text, std::move(args));
        }
        while (true) {
          IFL_ASSIGN_OR_RETURN(Term arg, ParseExpr());
          args.push_back(std::move(arg));
          if (Peek().kind == Tok::kComma) {
            Take();
            continue;
          }
          if (Peek().kind == Tok::kRParen) {
            Take();
            return Term::Call(t.text, std::move(args));
          }
          return Fail(Peek(), fmt::format("expected ',' or ')' in the arguments of {} (opened at "
                                          "'{}('), found {}",
                                          t.text, t.text, Describe(Peek())));
        }
      }
      case Tok::kLBracket:
      case Tok::kLParen: {
        Take();
        if (t.kind == Tok::kLParen && StartsSExpression()) return ParseSExpression();
        IFL_ASSIGN_OR_RETURN(Term first, ParseExpr());
        if (t.kind == Tok::kLParen && Peek().kind == Tok::kRParen) {
          Take();
          return first;  // grouping
        }
        if (Peek().kind != Tok::kComma) {
          return Fail(Peek(),
                      fmt::format("expected ',' between the bounds of an interval{}, "
                                  "found {}",
                                  t.kind == Tok::kLParen ? " or ')'" : "", Describe(Peek())));
        }
        Take();
        IFL_ASSIGN_OR_RETURN(Term second, ParseExpr());
        const Token close = Peek();
        if (close.kind != Tok::kRBracket && close.kind != Tok::kRParen) {
          return Fail(close, fmt::format("expected ']' or ')' to close the interval opened with "
                                         "'{}', found {}",
                                         t.text, Describe(close)));
        }
        Take();
        return Term::Interval(std::move(first), std::move(second), t.kind == Tok::kLParen,
                              close.kind == Tok::kRParen);
      }
      case Tok::kInvalid:
        return Fail(t, t.text);
      default:
        return Fail(
            t, fmt::format("expected a name, ?role, number or interval, found {}", Describe(t)));
    }
  }

  // After '(': a Lisp/PDDL-style application `(clear_path object_1)` as in the official
  // planner's examples: a name followed by a space and an argument, not an operator.
  bool StartsSExpression() const {
    if (Peek().kind != Tok::kIdent || index_ + 1 >= tokens_.size()) return false;
    const Token& name = Peek();
    const Token& next = tokens_[index_ + 1];
    switch (next.kind) {
      case Tok::kIdent:
      case Tok::kRole:
      case Tok::kNumber:
        return true;
      case Tok::kLParen:
        return next.offset > name.offset + name.length;  // "f (x)", not "f(x)"
      default:
        return false;
    }
  }

  // `(name arg arg ...)` with the '(' taken; arguments are primaries (maybe nested lists).
  Result<Term> ParseSExpression() {
    if (++depth_ > kMaxDepth) return Fail(Peek(), "expression nested too deeply");
    const Token name = Take();
    std::vector<Term> args;
    while (Peek().kind != Tok::kRParen) {
      if (Peek().kind == Tok::kComma) {
        Take();
        continue;
      }
      if (Peek().kind == Tok::kEnd) {
        return Fail(Peek(),
                    fmt::format("expected ')' to close '({} ...', found end of input", name.text));
      }
      IFL_ASSIGN_OR_RETURN(Term arg, ParseUnary());
      args.push_back(std::move(arg));
    }
    Take();
    --depth_;
    return Term::Call(name.text, std::move(args));
  }

  static constexpr int kMaxDepth = 200;

  std::string_view text_;
  std::string_view source_;
  TextOrigin origin_;
  std::vector<Token> tokens_;
  std::size_t index_ = 0;
  int depth_ = 0;
};

}  // namespace

Result<Constraint> ParseConstraint(std::string_view text, std::string_view source,
                                   TextOrigin origin) {
  return Parser(text, source, origin).ParseConstraint();
}

Result<Term> ParseTerm(std::string_view text, std::string_view source) {
  return Parser(text, source).ParseWholeTerm();
}

}  // namespace ifl::constraints
