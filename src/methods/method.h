// The interface every planning method implements (InstructFlow, and later PRoC3S, LLM³,
// Code-as-Policies and the ablations): one episode on one task scene, through one provider
// and one program runtime, reporting progress to an observer and returning the episode record.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/json.h"
#include "domains/task_instance.h"
#include "llm/accounting.h"
#include "llm/provider.h"
#include "program/python_program.h"

namespace ifl::methods {

class EpisodeObserver;

// One episode: a task instance of any domain (domains/task_catalog.h MakeInstance or
// LoadInstance). The agents see its observed state (which carries the pose noise of Table 3
// when the instance was made WithObservationNoise); simulators and execution use the truth.
struct EpisodeSpec {
  const domains::TaskInstance* instance = nullptr;
  std::uint64_t seed = 0;  // the episode seed (CCSP streams, execution noise)
  std::string llm_spec;    // recorded only ("openai:gpt-4o", "replay:...")
};

struct MethodServices {
  llm::Provider* provider = nullptr;
  program::ProgramRuntime* runtime = nullptr;
  EpisodeObserver* observer = nullptr;  // may be null
  // Applied to every feedback text before a model reads it (Table 4's incorrect or incomplete
  // feedback); `round` is the round whose check produced it. Empty: the text is unchanged.
  std::function<std::string(std::string_view feedback, int round)> perturb_feedback;

  std::string PerturbFeedback(std::string_view feedback, int round) const {
    return perturb_feedback ? perturb_feedback(feedback, round) : std::string(feedback);
  }
};

// How an episode ended. "success": the goal check passed after execution; "failure": the
// feedback budget ran out; "agent_error": a model reply stayed unusable after a re-ask;
// "llm_error": the provider failed (network, a replay miss).
// Infrastructure failures (a sandbox worker that cannot start, a twin that cannot be built)
// are not outcomes: RunEpisode returns them as an Error, so they never reach the model nor
// use a feedback round, and the benchmark retries the episode later.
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
  // Errors only for infrastructure failures (see above); everything that happens inside the
  // episode, model failures included, is part of the outcome and its record.
  virtual Result<EpisodeOutcome> RunEpisode(const EpisodeSpec& spec, MethodServices& services) = 0;
};

}  // namespace ifl::methods
