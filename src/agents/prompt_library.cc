#include "agents/prompt_library.h"

#include <fmt/core.h>

#include <algorithm>
#include <map>

namespace ifl::agents {

namespace embedded {
const std::map<std::string, std::string_view (*)(), std::less<>>& PromptTable();
}  // namespace embedded

std::vector<std::string> PromptNames() {
  std::vector<std::string> names;
  for (const auto& [name, fn] : embedded::PromptTable()) names.push_back(name);
  return names;
}

Result<std::string_view> PromptTemplate(std::string_view name) {
  const auto& table = embedded::PromptTable();
  if (auto it = table.find(name); it != table.end()) return it->second();
  std::string known;
  for (const auto& n : PromptNames()) known += (known.empty() ? "" : ", ") + n;
  return MakeError(ErrorCode::kNotFound,
                   fmt::format("no prompt template \"{}\" (known: {})", name, known));
}

Result<std::string> RenderTemplate(std::string_view text, const PromptVars& vars,
                                   std::string_view source) {
  std::string out;
  out.reserve(text.size() * 2);
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t open = text.find("{{", pos);
    if (open == std::string_view::npos) {
      out.append(text.substr(pos));
      break;
    }
    out.append(text.substr(pos, open - pos));
    const int line = 1 + int(std::count(text.begin(), text.begin() + long(open), '\n'));
    const std::size_t close = text.find("}}", open + 2);
    if (close == std::string_view::npos) {
      return MakeError(ErrorCode::kParse, "unterminated \"{{\" placeholder",
                       fmt::format("{}:{}", source, line));
    }
    const std::string_view name = text.substr(open + 2, close - open - 2);
    auto it = vars.find(name);
    if (it == vars.end()) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("placeholder {{{{{}}}}} has no value", name),
                       fmt::format("{}:{}", source, line));
    }
    out.append(it->second);
    pos = close + 2;
  }
  return out;
}

Result<std::string> RenderPrompt(std::string_view name, const PromptVars& vars) {
  IFL_ASSIGN_OR_RETURN(std::string_view text, PromptTemplate(name));
  return RenderTemplate(text, vars, fmt::format("prompts/{}.md", name));
}

Result<std::string> SharedPreamble(std::string_view domain, std::string_view api_source) {
  IFL_ASSIGN_OR_RETURN(std::string_view system, PromptTemplate("shared/system"));
  IFL_ASSIGN_OR_RETURN(std::string_view skills, PromptTemplate(fmt::format("{}/skills", domain)));
  // A domain whose frame is not the tabletop's (drawing: canvas units) has its own preface.
  auto preface = PromptTemplate(fmt::format("{}/skill_preface", domain));
  if (!preface) preface = PromptTemplate("shared/skill_preface");
  if (!preface) return std::unexpected(preface.error());
  std::string api(api_source);
  while (!api.empty() && api.back() == '\n') api.pop_back();
  return fmt::format("{}\n```python\n{}\n```\n\n{}\n{}", system, api, *preface, skills);
}

}  // namespace ifl::agents
