#include "agents/constraint_generator.h"

#include <fmt/core.h>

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
  ReplyParser<InducedConstraint> parse = [](std::string_view reply) -> Result<InducedConstraint> {
    IFL_ASSIGN_OR_RETURN(constraints::ConstraintReply parsed,
                         constraints::ParseConstraintReply(reply));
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
