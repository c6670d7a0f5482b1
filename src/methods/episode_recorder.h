// The parts of an episode record every method shares (docs/episode-record.md): the header
// (method, task, seed, goal, model, options, state, scene), the model exchanges and token
// accounting of the episode's agents, timings and the result. A method adds its rounds and
// calls Finish once; the agents' context it hands out logs into this record.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "agents/model_exchange.h"
#include "core/json.h"
#include "llm/accounting.h"
#include "methods/method.h"

namespace ifl::methods {

class EpisodeRecorder {
 public:
  // `options` is the method's options as JSON (record["options"]).
  EpisodeRecorder(const EpisodeSpec& spec, std::string_view method, const llm::Provider& provider,
                  Json options);

  // An agent context whose calls are tagged "<method>/<task>/seed<N>", accounted and logged
  // into this record.
  agents::AgentContext MakeContext(llm::Provider* provider, double temperature);

  Json& record() { return record_; }
  void AddRound(Json round) { record_["rounds"].push_back(std::move(round)); }
  int rounds_recorded() const { return int(record_["rounds"].size()); }

  // Completes the record (exchanges, tokens, timings, result) and returns the outcome;
  // `observer` (may be null) gets OnResult. Call once.
  EpisodeOutcome Finish(bool success, std::string status, int feedback_rounds, std::string reason,
                        EpisodeObserver* observer);

 private:
  std::string episode_tag_;
  Json record_;
  std::shared_ptr<llm::Accounting> accounting_;
  std::vector<agents::ModelExchange> exchanges_;
  std::chrono::steady_clock::time_point start_;
  bool finished_ = false;
};

}  // namespace ifl::methods
