#include "agents/constraint_generator.h"

#include <fmt/core.h>

#include <set>

#include "agents/prompt_library.h"
#include "constraints/printer.h"
#include "constraints/vocabulary.h"

namespace ifl::agents {

namespace {

// "ClearOf, ProximitySafe (spatial safety); On, Inside (spatial relation); ..."
std::string PredicateExamples() {
  std::string out;
  for (constraints::Category c : constraints::AllCategories()) {
    std::string names;
    for (const auto& p : constraints::Vocabulary()) {
      if (p.category != c) continue;
      names += fmt::format("{}{}", names.empty() ? "" : ", ", p.name);
    }
    if (names.empty()) continue;
    out += fmt::format("{}{} ({})", out.empty() ? "" : "; ", names, constraints::ToString(c));
  }
  return out;
}

// "object_9" -> "object_"; empty when the name does not end in "_<digits>".
std::string NumberedPrefix(std::string_view name) {
  const std::size_t u = name.find_last_of('_');
  if (u == std::string_view::npos || u + 1 == name.size()) return {};
  for (char c : name.substr(u + 1)) {
    if (c < '0' || c > '9') return {};
  }
  return std::string(name.substr(0, u + 1));
}

// A constraint about an object the scene does not hold (object_9 among object_1..object_7)
// cannot be acted on: an error fit for a re-ask. Only names numbered like the scene's own
// objects are checked; others may be parameters or roles (offset_z, gripper).
Status CheckObjectsExist(const constraints::Constraint& c, const sim::Scene* scene) {
  if (scene == nullptr || scene->objects.empty()) return {};
  std::set<std::string> prefixes;
  std::string names;
  for (const sim::SceneObject& o : scene->objects) {
    if (std::string p = NumberedPrefix(o.name); !p.empty()) prefixes.insert(p);
    names += fmt::format("{}{}", names.empty() ? "" : ", ", o.name);
  }
  for (const std::string& symbol : constraints::Symbols(c)) {
    if (scene->Find(symbol) != nullptr || !prefixes.contains(NumberedPrefix(symbol))) continue;
    return MakeError(ErrorCode::kParse,
                     fmt::format("the constraint names {}, which is not an object of this scene "
                                 "(its objects: {})",
                                 symbol, names),
                     "SymbolicConstraint");
  }
  return {};
}

}  // namespace

std::string InducedConstraint::ForPlanner() const {
  std::string out = fmt::format("Symbolic constraint: {}\n", printed);
  if (!reply.explanation.empty()) out += fmt::format("Diagnosis: {}\n", reply.explanation);
  return out;
}

Result<InducedConstraint> InduceConstraint(AgentContext& context, const TaskInputs& inputs,
                                           const ConstraintInputs& failure) {
  std::string program = failure.program;
  while (!program.empty() && program.back() == '\n') program.pop_back();
  IFL_ASSIGN_OR_RETURN(
      std::string user,
      RenderPrompt("roles/constraint_generator", {{"task_goal", inputs.goal},
                                                  {"initial_state", inputs.state_text},
                                                  {"program", program},
                                                  {"failure_feedback", failure.feedback},
                                                  {"diagnostics", failure.diagnostics},
                                                  {"predicate_examples", PredicateExamples()}}));
  const sim::Scene* scene = inputs.scene;
  ReplyParser<InducedConstraint> parse =
      [scene](std::string_view reply) -> Result<InducedConstraint> {
    IFL_ASSIGN_OR_RETURN(constraints::ConstraintReply parsed,
                         constraints::ParseConstraintReply(reply));
    IFL_TRY(CheckObjectsExist(parsed.constraint, scene));
    InducedConstraint out;
    out.printed = constraints::Print(parsed.constraint);
    out.reply = std::move(parsed);
    return out;
  };
  return AskParsed(context, "constraints", "diagnose",
                   {llm::Message::System(inputs.preamble), llm::Message::User(std::move(user))},
                   parse);
}

}  // namespace ifl::agents
