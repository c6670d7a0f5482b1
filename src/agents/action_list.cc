#include "agents/action_list.h"

#include <fmt/core.h>

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>

#include "program/code_extraction.h"

namespace ifl::agents {

namespace {

enum class Tok { kName, kNumber, kString, kPunct, kEnd };

struct Token {
  Tok kind = Tok::kEnd;
  std::string text;  // name, punctuation, or the decoded string
  double number = 0.0;
  int line = 1, column = 1;
};

std::string Where(int line, int column) {
  return fmt::format("code line {}, column {}", line, column);
}

std::unexpected<Error> ErrorAt(const Token& t, std::string message) {
  return MakeError(ErrorCode::kParse, std::move(message), Where(t.line, t.column));
}

std::string Describe(const Token& t) {
  switch (t.kind) {
    case Tok::kName:
      return fmt::format("the name `{}`", t.text);
    case Tok::kNumber:
      return fmt::format("the number {}", t.text);
    case Tok::kString:
      return fmt::format("the string \"{}\"", t.text);
    case Tok::kPunct:
      return fmt::format("`{}`", t.text);
    case Tok::kEnd:
      return "the end of the code";
  }
  return "?";
}

// Splits the code into tokens; comments and line breaks are dropped (the grammar has no
// statements other than the one assignment, so line structure carries no meaning).
Result<std::vector<Token>> Tokenize(std::string_view code) {
  std::vector<Token> out;
  int line = 1, column = 1;
  std::size_t i = 0;
  auto advance = [&](std::size_t n) {
    for (std::size_t k = 0; k < n && i < code.size(); ++k, ++i) {
      if (code[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
  };
  while (i < code.size()) {
    const char c = code[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\\') {
      advance(1);
      continue;
    }
    if (c == '#') {
      while (i < code.size() && code[i] != '\n') advance(1);
      continue;
    }
    Token t;
    t.line = line;
    t.column = column;
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t j = i;
      while (j < code.size() &&
             (std::isalnum(static_cast<unsigned char>(code[j])) || code[j] == '_')) {
        ++j;
      }
      t.kind = Tok::kName;
      t.text = std::string(code.substr(i, j - i));
      advance(j - i);
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               (c == '.' && i + 1 < code.size() &&
                std::isdigit(static_cast<unsigned char>(code[i + 1])))) {
      std::size_t j = i;
      while (j < code.size() && (std::isdigit(static_cast<unsigned char>(code[j])) ||
                                 code[j] == '.' || code[j] == '_')) {
        ++j;
      }
      if (j < code.size() && (code[j] == 'e' || code[j] == 'E')) {
        std::size_t k = j + 1;
        if (k < code.size() && (code[k] == '+' || code[k] == '-')) ++k;
        if (k < code.size() && std::isdigit(static_cast<unsigned char>(code[k]))) {
          j = k;
          while (j < code.size() && std::isdigit(static_cast<unsigned char>(code[j]))) ++j;
        }
      }
      std::string literal(code.substr(i, j - i));
      std::string digits;
      for (char d : literal) {
        if (d != '_') digits += d;
      }
      double value = 0.0;
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
      if (ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value)) {
        return MakeError(ErrorCode::kParse, fmt::format("`{}` is not a number", literal),
                         Where(line, column));
      }
      t.kind = Tok::kNumber;
      t.text = literal;
      t.number = value;
      advance(j - i);
    } else if (c == '"' || c == '\'') {
      std::string value;
      std::size_t j = i + 1;
      bool closed = false;
      while (j < code.size() && code[j] != '\n') {
        if (code[j] == '\\' && j + 1 < code.size()) {
          value += code[j + 1];
          j += 2;
          continue;
        }
        if (code[j] == c) {
          closed = true;
          break;
        }
        value += code[j++];
      }
      if (!closed) {
        return MakeError(ErrorCode::kParse, "unterminated string", Where(line, column));
      }
      t.kind = Tok::kString;
      t.text = std::move(value);
      advance(j + 1 - i);
    } else if (std::string_view("()[],=+-*/.:").find(c) != std::string_view::npos) {
      t.kind = Tok::kPunct;
      t.text = std::string(1, c);
      advance(1);
    } else {
      return MakeError(ErrorCode::kParse,
                       fmt::format("unexpected character '{}' in a grounded plan", c),
                       Where(line, column));
    }
    out.push_back(std::move(t));
  }
  Token end;
  end.kind = Tok::kEnd;
  end.line = line;
  end.column = column;
  out.push_back(std::move(end));
  return out;
}

class Parser {
 public:
  explicit Parser(std::vector<Token> tokens) : tokens_(std::move(tokens)) {}

  Result<Plan> Program() {
    const Token& first = Peek();
    if (first.kind == Tok::kEnd) {
      return ErrorAt(first, "the code is empty; expected `gen_plan = [Action(...), ...]`");
    }
    if (!IsName(first, "gen_plan")) {
      return ErrorAt(first, fmt::format("expected the assignment `gen_plan = [...]`, found {}; "
                                        "the block must hold only that one literal list (no "
                                        "functions, variables or imports)",
                                        Describe(first)));
    }
    Next();
    IFL_TRY(Expect("=", "after `gen_plan`"));
    IFL_ASSIGN_OR_RETURN(Plan plan, ActionList());
    if (Peek().kind != Tok::kEnd) {
      return ErrorAt(Peek(), fmt::format("unexpected {} after the list; the block must hold "
                                         "only the assignment `gen_plan = [...]`",
                                         Describe(Peek())));
    }
    return plan;
  }

 private:
  const Token& Peek(std::size_t ahead = 0) const {
    return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)];
  }
  const Token& Next() {
    const Token& t = Peek();
    if (pos_ < tokens_.size() - 1) ++pos_;
    return t;
  }
  static bool IsPunct(const Token& t, std::string_view p) {
    return t.kind == Tok::kPunct && t.text == p;
  }
  static bool IsName(const Token& t, std::string_view n) {
    return t.kind == Tok::kName && t.text == n;
  }
  Status Expect(std::string_view p, std::string_view context) {
    if (!IsPunct(Peek(), p)) {
      return ErrorAt(Peek(),
                     fmt::format("expected `{}` {}, found {}", p, context, Describe(Peek())));
    }
    Next();
    return {};
  }

  // "[" items "]" or "(" items ")"; calls `item` for each element.
  template <typename F>
  Status Sequence(std::string_view what, F&& item) {
    const Token& open = Peek();
    std::string close;
    if (IsPunct(open, "[")) {
      close = "]";
    } else if (IsPunct(open, "(")) {
      close = ")";
    } else {
      return ErrorAt(open, fmt::format("expected {} in `[...]`, found {}", what, Describe(open)));
    }
    Next();
    while (!IsPunct(Peek(), close)) {
      IFL_TRY(item());
      if (IsPunct(Peek(), ",")) {
        Next();
        continue;
      }
      if (!IsPunct(Peek(), close)) {
        return ErrorAt(Peek(), fmt::format("expected `,` or `{}` in {}, found {}", close, what,
                                           Describe(Peek())));
      }
    }
    Next();
    return {};
  }

  Result<Plan> ActionList() {
    Plan plan;
    IFL_TRY(Sequence("the list of actions", [&]() -> Status {
      IFL_ASSIGN_OR_RETURN(Action a, ParseAction());
      plan.push_back(std::move(a));
      return {};
    }));
    return plan;
  }

  Result<Action> ParseAction() {
    const Token& head = Peek();
    if (!IsName(head, "Action")) {
      return ErrorAt(
          head, fmt::format("expected `Action(name, [parameters])`, found {}", Describe(head)));
    }
    Next();
    IFL_TRY(Expect("(", "after `Action`"));
    Action action;
    bool have_name = false, have_params = false;
    for (int index = 0; !IsPunct(Peek(), ")"); ++index) {
      std::string key;
      if (Peek().kind == Tok::kName && IsPunct(Peek(1), "=")) {
        key = Next().text;
        Next();
        if (key != "name" && key != "params") {
          return ErrorAt(Peek(),
                         fmt::format("Action has no argument `{}` (only name and params)", key));
        }
      } else {
        key = index == 0 ? "name" : index == 1 ? "params" : "";
        if (key.empty()) {
          return ErrorAt(Peek(), "Action takes two arguments: the skill name and its parameters");
        }
      }
      if (key == "name") {
        if (have_name) return ErrorAt(Peek(), "Action's name is given twice");
        if (Peek().kind != Tok::kString) {
          return ErrorAt(Peek(), fmt::format("the skill name must be a string literal such as "
                                             "\"pick\", found {}",
                                             Describe(Peek())));
        }
        action.name = Next().text;
        have_name = true;
      } else {
        if (have_params) return ErrorAt(Peek(), "Action's parameters are given twice");
        IFL_TRY(Sequence("the action's parameters", [&]() -> Status {
          IFL_ASSIGN_OR_RETURN(ActionParam p, Param());
          action.params.push_back(std::move(p));
          return {};
        }));
        have_params = true;
      }
      if (IsPunct(Peek(), ",")) {
        Next();
      } else if (!IsPunct(Peek(), ")")) {
        return ErrorAt(
            Peek(), fmt::format("expected `,` or `)` in Action(...), found {}", Describe(Peek())));
      }
    }
    if (!have_name || !have_params) {
      return ErrorAt(Peek(), fmt::format("Action(...) lacks its {}",
                                         have_name ? "parameter list" : "skill name"));
    }
    Next();
    return action;
  }

  Result<ActionParam> Param() {
    const Token& t = Peek();
    if (t.kind == Tok::kString) return ActionParam(Next().text);
    if (IsName(t, "RavenPose") || IsName(t, "RavenGrasp")) {
      IFL_ASSIGN_OR_RETURN(Pose pose, ParsePose());
      return ActionParam(pose);
    }
    IFL_ASSIGN_OR_RETURN(double v, Expression());
    return ActionParam(v);
  }

  Result<Pose> ParsePose() {
    const std::string type = Next().text;
    IFL_TRY(Expect("(", fmt::format("after `{}`", type)));
    static constexpr std::array<std::string_view, 6> kFields = {"x",    "y",     "z",
                                                                "roll", "pitch", "yaw"};
    std::array<double, 6> v{};
    std::array<bool, 6> set{};
    bool keywords = false;
    for (std::size_t index = 0; !IsPunct(Peek(), ")"); ++index) {
      std::size_t field = index;
      if (Peek().kind == Tok::kName && IsPunct(Peek(1), "=")) {
        const Token& key = Next();
        Next();
        auto it = std::find(kFields.begin(), kFields.end(), key.text);
        if (it == kFields.end()) {
          return ErrorAt(
              key, fmt::format("{} has no field `{}` (x, y, z, roll, pitch, yaw)", type, key.text));
        }
        field = std::size_t(it - kFields.begin());
        keywords = true;
      } else if (keywords) {
        return ErrorAt(Peek(), "a positional value follows a keyword value");
      } else if (index >= kFields.size()) {
        return ErrorAt(Peek(), fmt::format("{} takes at most 6 values", type));
      }
      if (set[field]) {
        return ErrorAt(Peek(), fmt::format("{} field `{}` is given twice", type, kFields[field]));
      }
      IFL_ASSIGN_OR_RETURN(v[field], Expression());
      set[field] = true;
      if (IsPunct(Peek(), ",")) {
        Next();
      } else if (!IsPunct(Peek(), ")")) {
        return ErrorAt(Peek(), fmt::format("expected `,` or `)` in {}(...), found {}", type,
                                           Describe(Peek())));
      }
    }
    Next();
    return Pose::FromXyzRpy(v[0], v[1], v[2], v[3], v[4], v[5]);
  }

  // Constant arithmetic: sum := product {(+|-) product}; product := unary {(*|/) unary}.
  Result<double> Expression() {
    IFL_ASSIGN_OR_RETURN(double value, Product());
    while (IsPunct(Peek(), "+") || IsPunct(Peek(), "-")) {
      const bool plus = Next().text == "+";
      IFL_ASSIGN_OR_RETURN(double rhs, Product());
      value = plus ? value + rhs : value - rhs;
    }
    return value;
  }
  Result<double> Product() {
    IFL_ASSIGN_OR_RETURN(double value, Unary());
    while (IsPunct(Peek(), "*") || IsPunct(Peek(), "/")) {
      const Token& op = Next();
      IFL_ASSIGN_OR_RETURN(double rhs, Unary());
      if (op.text == "/" && rhs == 0.0) return ErrorAt(op, "division by zero");
      value = op.text == "*" ? value * rhs : value / rhs;
    }
    return value;
  }
  Result<double> Unary() {
    if (IsPunct(Peek(), "-")) {
      Next();
      IFL_ASSIGN_OR_RETURN(double v, Unary());
      return -v;
    }
    if (IsPunct(Peek(), "+")) {
      Next();
      return Unary();
    }
    const Token& t = Peek();
    if (t.kind == Tok::kNumber) return Next().number;
    if (IsPunct(t, "(")) {
      Next();
      IFL_ASSIGN_OR_RETURN(double v, Expression());
      IFL_TRY(Expect(")", "to close the parenthesis"));
      return v;
    }
    if (IsName(t, "pi")) {
      Next();
      return std::numbers::pi;
    }
    if ((IsName(t, "math") || IsName(t, "np") || IsName(t, "numpy")) && IsPunct(Peek(1), ".") &&
        IsName(Peek(2), "pi")) {
      Next();
      Next();
      Next();
      return std::numbers::pi;
    }
    if (t.kind == Tok::kName) {
      return ErrorAt(t, fmt::format("`{}` is a name, but a grounded plan holds only literal "
                                    "values: write the number itself",
                                    t.text));
    }
    return ErrorAt(
        t, fmt::format("expected a number, a string or RavenPose(...), found {}", Describe(t)));
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

}  // namespace

Result<Plan> ParseActionList(std::string_view code) {
  IFL_ASSIGN_OR_RETURN(std::vector<Token> tokens, Tokenize(code));
  return Parser(std::move(tokens)).Program();
}

Result<ActionListReply> ParseActionListReply(std::string_view reply) {
  IFL_ASSIGN_OR_RETURN(program::ExtractedCode extracted, program::ExtractProgramCode(reply));
  auto plan = ParseActionList(extracted.code);
  if (!plan) {
    Error e = plan.error();
    // "code line L, ..." -> also the reply line when the code is one contiguous block.
    if (extracted.blocks == 1 && e.where.starts_with("code line ")) {
      int line = 0;
      const std::string_view rest = std::string_view(e.where).substr(10);
      std::from_chars(rest.data(), rest.data() + rest.size(), line);
      if (line > 0) e.where += fmt::format(" (reply line {})", extracted.first_line + line - 1);
    }
    return std::unexpected(std::move(e));
  }
  ActionListReply out;
  out.reply = std::string(reply);
  out.code = std::move(extracted.code);
  out.plan = std::move(*plan);
  if (!extracted.note.empty()) out.warnings.push_back(extracted.note);
  return out;
}

}  // namespace ifl::agents
