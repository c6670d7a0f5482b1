// The prompt templates of prompts/ (embedded in the binary at build time) and their
// rendering: `{{name}}` placeholders replaced from a map, where a placeholder without a value
// is an error naming it and its line, never a silent empty string. Also the shared preamble
// (system prompt + domain API + skill preface + domain skills) every agent's chat starts with.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace ifl::agents {

using PromptVars = std::map<std::string, std::string, std::less<>>;

// A template by its path under prompts/ without ".md": "roles/planner_construct",
// "shared/system", "blocks/skills". Unknown names are an error listing the known ones.
Result<std::string_view> PromptTemplate(std::string_view name);
std::vector<std::string> PromptNames();

// Replaces every {{name}} in `text`. Errors: a placeholder with no value in `vars`
// (where = "<source>:<line>"), or an unterminated "{{".
Result<std::string> RenderTemplate(std::string_view text, const PromptVars& vars,
                                   std::string_view source);
// PromptTemplate(name) rendered with `vars`.
Result<std::string> RenderPrompt(std::string_view name, const PromptVars& vars);

// The system message of every agent: shared/system, the domain's API source verbatim (in a
// ```python fence), the skill preface and <domain>/skills. The preface is <domain>/skill_preface
// when the domain has one (drawing: the canvas frame), else shared/skill_preface (the tabletop
// frame). A domain without <domain>/skills is an error.
Result<std::string> SharedPreamble(std::string_view domain, std::string_view api_source);

}  // namespace ifl::agents
