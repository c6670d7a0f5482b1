#include "constraints/constraint_reply.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <vector>

#include "constraints/parser.h"
#include "constraints/printer.h"
#include "core/json.h"
#include "core/json_candidates.h"

namespace ifl::constraints {
namespace {

std::string NormaliseKey(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (std::isalnum(static_cast<unsigned char>(c)) != 0) {
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  return out;
}

bool IsConstraintKey(std::string_view key) {
  const std::string k = NormaliseKey(key);
  return k == "symbolicconstraint" || k == "symbolicconstraints" || k == "constraint" ||
         k == "constraints" || k == "symbolicpredicate" || k == "symbolicpredicates";
}

bool IsExplanationKey(std::string_view key) {
  const std::string k = NormaliseKey(key);
  return k == "explanation" || k == "diagnosis" || k == "reason" || k == "reasoning";
}

// Reads the JSON string literal starting at text[pos] == '"', tolerating bad escapes (a model
// writing LaTeX "\in" inside JSON): unknown escapes keep the backslash.
std::optional<std::string> LenientString(std::string_view text, std::size_t pos) {
  if (pos >= text.size() || text[pos] != '"') return std::nullopt;
  std::string out;
  for (std::size_t i = pos + 1; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') return out;
    if (c == '\\' && i + 1 < text.size()) {
      const char e = text[++i];
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'n':
          out += ' ';
          break;
        case 't':
          out += ' ';
          break;
        default:
          out += '\\';
          out += e;
          break;
      }
      continue;
    }
    out += c;
  }
  return std::nullopt;
}

// Finds `"<key>" : "<value>"` for a key accepted by `accept`, without a full JSON parse.
std::optional<std::string> LenientField(std::string_view text, bool (*accept)(std::string_view)) {
  for (std::size_t q = text.find('"'); q != std::string_view::npos; q = text.find('"', q + 1)) {
    const std::size_t end = text.find('"', q + 1);
    if (end == std::string_view::npos) break;
    const std::string_view key = text.substr(q + 1, end - q - 1);
    std::size_t i = end + 1;
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])) != 0) ++i;
    if (accept(key) && i < text.size() && text[i] == ':') {
      ++i;
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])) != 0) ++i;
      if (auto value = LenientString(text, i)) return value;
    }
    q = end;
  }
  return std::nullopt;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())) != 0) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())) != 0) s.remove_suffix(1);
  return s;
}

bool IsDecoration(char c) {
  return c == '*' || c == '`' || c == '$' || std::isspace(static_cast<unsigned char>(c)) != 0;
}

// Strips markdown emphasis, backticks, maths delimiters and spaces at both ends.
std::string_view StripDecoration(std::string_view s) {
  while (!s.empty() && IsDecoration(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsDecoration(s.back())) s.remove_suffix(1);
  return s;
}

// Strips list bullets, emphasis, backticks, `$` and a leading label ("Constraint:", "φ :=").
// Returns the remainder and whether a label was present.
std::pair<std::string_view, bool> StripLine(std::string_view line) {
  line = Trim(line);
  for (std::string_view bullet : {"- ", "* ", "• "}) {
    if (line.starts_with(bullet)) line = Trim(line.substr(bullet.size()));
  }
  line = StripDecoration(line);
  bool labelled = false;
  const std::size_t colon = line.find(':');
  if (colon != std::string_view::npos && colon < 40) {
    std::string label = NormaliseKey(line.substr(0, colon));
    if (label.find("constraint") != std::string::npos || label == "φ" || label.empty() ||
        label == "phi" || label.find("predicate") != std::string::npos) {
      std::string_view rest = line.substr(colon + 1);
      if (rest.starts_with("=")) rest.remove_prefix(1);  // "φ := ..."
      line = StripDecoration(rest);
      labelled = true;
    }
  }
  return {line, labelled};
}

bool HasStructure(const Constraint& c) {
  for (const Atom& atom : c.atoms) {
    if (atom.has_comparison || atom.lhs.kind == TermKind::kCall) return true;
  }
  return false;
}

// A numeric constant term's value (a number or a negated number).
std::optional<double> ConstantValue(const Term& t) {
  if (t.kind == TermKind::kNumber) return t.number;
  if (t.kind == TermKind::kNegate && t.args.size() == 1) {
    if (auto v = ConstantValue(t.args[0])) return -*v;
  }
  return std::nullopt;
}

// The first interval with constant ends that holds no value ([0.04, 0], (0.1, 0.1]).
const Term* EmptyInterval(const Term& t) {
  if (t.kind == TermKind::kInterval && t.args.size() == 2) {
    const auto lo = ConstantValue(t.args[0]);
    const auto hi = ConstantValue(t.args[1]);
    if (lo && hi && (*lo > *hi || (*lo == *hi && (t.lower_open || t.upper_open)))) return &t;
  }
  for (const Term& a : t.args) {
    if (const Term* e = EmptyInterval(a)) return e;
  }
  return nullptr;
}

// A constraint the planner can act on is short: a few atoms that explain one failure. A huge
// one would only inflate every later prompt.
Status CheckUsable(const Constraint& c, std::string_view source) {
  if (c.atoms.size() > kMaxConstraintAtoms) {
    return MakeError(ErrorCode::kParse,
                     fmt::format("the constraint has {} atoms; at most {} are accepted: give the "
                                 "few conditions that explain the failure",
                                 c.atoms.size(), kMaxConstraintAtoms),
                     std::string(source));
  }
  for (std::size_t i = 0; i < c.atoms.size(); ++i) {
    for (const Term* side : {&c.atoms[i].lhs, &c.atoms[i].rhs}) {
      if (const Term* e = EmptyInterval(*side)) {
        return MakeError(
            ErrorCode::kParse,
            fmt::format("atom {} ({}) uses the empty interval {}: its lower bound must "
                        "be below its upper bound",
                        i + 1, Print(c.atoms[i]), Print(*e)),
            std::string(source));
      }
    }
  }
  return {};
}

Result<ConstraintReply> FromText(std::string text, std::string explanation, bool from_json,
                                 std::string_view source) {
  if (text.size() > kMaxConstraintBytes) {
    return MakeError(ErrorCode::kParse,
                     fmt::format("the constraint is {} bytes long; at most {} are accepted: give "
                                 "the few conditions that explain the failure",
                                 text.size(), kMaxConstraintBytes),
                     std::string(source));
  }
  auto parsed = ParseConstraint(text, source);
  if (!parsed) return std::unexpected(parsed.error().WithContext("the constraint does not parse"));
  IFL_TRY(CheckUsable(*parsed, source));
  ConstraintReply reply;
  reply.text = std::move(text);
  reply.constraint = std::move(*parsed);
  reply.explanation = std::move(explanation);
  reply.from_json = from_json;
  return reply;
}

}  // namespace

Result<ConstraintReply> ParseConstraintReply(std::string_view reply) {
  // 1. JSON objects holding a constraint field.
  for (const JsonCandidate& candidate : FindJsonCandidates(reply, {.arrays = false})) {
    auto json = ParseJson(candidate.text, "reply");
    if (json && json->is_object()) {
      std::optional<std::string> constraint_text;
      std::string explanation;
      for (const auto& [key, value] : json->items()) {
        if (IsConstraintKey(key) && !constraint_text) {
          if (value.is_string()) {
            constraint_text = value.get<std::string>();
          } else if (value.is_array()) {
            std::string joined;
            for (const Json& item : value) {
              if (!item.is_string()) {
                return MakeError(ErrorCode::kParse,
                                 fmt::format("'{}' must be a string or an array of strings", key),
                                 "reply");
              }
              if (!joined.empty()) joined += " ∧ ";
              joined += item.get<std::string>();
            }
            constraint_text = joined;
          } else {
            return MakeError(ErrorCode::kParse,
                             fmt::format("'{}' must be a string, found {}", key, value.type_name()),
                             "reply");
          }
        } else if (IsExplanationKey(key) && value.is_string()) {
          explanation = value.get<std::string>();
        }
      }
      if (constraint_text)
        return FromText(*constraint_text, explanation, true, "SymbolicConstraint");
      continue;
    }
    // Not valid JSON (e.g. "\in" inside a string): read the fields leniently.
    if (auto text = LenientField(candidate.text, IsConstraintKey)) {
      return FromText(*text, LenientField(candidate.text, IsExplanationKey).value_or(""), true,
                      "SymbolicConstraint");
    }
  }
  if (auto text = LenientField(reply, IsConstraintKey)) {
    return FromText(*text, LenientField(reply, IsExplanationKey).value_or(""), true,
                    "SymbolicConstraint");
  }

  // 2. A plain line: a labelled one first, then the first line that is a constraint.
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start <= reply.size();) {
    std::size_t end = reply.find('\n', start);
    if (end == std::string_view::npos) end = reply.size();
    lines.push_back(reply.substr(start, end - start));
    start = end + 1;
  }
  std::optional<Error> first_error;
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const auto [body, labelled] = StripLine(lines[i]);
      if (body.empty() || (pass == 0 && !labelled)) continue;
      // error positions refer to the reply: its line, and the column inside that line
      const std::string_view line = lines[i];
      const TextOrigin origin{
          static_cast<int>(i + 1),
          1 + static_cast<int>(std::count_if(line.data(), body.data(), [](char c) {
            return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
          }))};
      const std::string source = "reply";
      auto parsed = ParseConstraint(body, source, origin);
      if (parsed && HasStructure(*parsed)) {
        std::string prose;
        for (std::size_t j = 0; j < lines.size(); ++j) {
          const std::string_view other = Trim(lines[j]);
          if (j == i || other.empty() || other.starts_with("```")) continue;
          if (!prose.empty()) prose += ' ';
          prose += other;
        }
        return FromText(std::string(body), prose, false, source);
      }
      if (!parsed && pass == 0) return std::unexpected(parsed.error());
      if (!parsed && !first_error && body.find('(') != std::string_view::npos) {
        first_error = parsed.error();
      }
    }
  }
  std::string message =
      "no symbolic constraint found: expected a JSON object {\"SymbolicConstraint\": \"...\", "
      "\"Explanation\": \"...\"} or a line such as 'Symbolic constraint: ClearOf(gripper, "
      "object_5)'";
  if (first_error) message += fmt::format(" (closest line: {})", first_error->ToString());
  return MakeError(ErrorCode::kParse, message, "reply");
}

}  // namespace ifl::constraints
