// The interface every planning method implements (InstructFlow, and later PRoC3S, LLM³,
// Code-as-Policies and the ablations): one episode on one task scene, through one provider
// and one program runtime, reporting progress to an observer and returning the episode record.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/json.h"
#include "domains/task.h"
#include "llm/accounting.h"
#include "llm/provider.h"
#include "program/python_program.h"
#include "sim/scene.h"

namespace ifl::methods {

class EpisodeObserver;

struct EpisodeSpec {
  const domains::Task* task = nullptr;
  std::uint64_t seed = 0;
  sim::Scene scene;      // task->SceneForSeed(seed), or a scene file
  std::string llm_spec;  // recorded only ("openai:gpt-4o", "replay:...")
};

struct MethodServices {
  llm::Provider* provider = nullptr;
  program::ProgramRuntime* runtime = nullptr;
  EpisodeObserver* observer = nullptr;  // may be null
};

// How an episode ended. "success": the goal check passed after execution; "failure": the
// feedback budget ran out; "agent_error": a model reply stayed unusable after a re-ask;
// "llm_error": the provider failed (network, a replay miss).
struct EpisodeOutcome {
  bool success = false;
  std::string status;
  int feedback_rounds = 0;  // feedback rounds used (0 = solved or stopped in round 0)
  std::string reason;       // one line
  Json record;              // the episode record (docs/episode-record.md)
};

class Method {
 public:
  virtual ~Method() = default;
  virtual std::string_view Name() const = 0;
  // Errors only for problems outside the episode (the twin cannot be built); everything that
  // happens inside it, model failures included, is part of the outcome and its record.
  virtual Result<EpisodeOutcome> RunEpisode(const EpisodeSpec& spec, MethodServices& services) = 0;
};

}  // namespace ifl::methods
