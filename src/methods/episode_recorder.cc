#include "methods/episode_recorder.h"

#include <fmt/core.h>

#include "core/check.h"
#include "methods/episode_observer.h"
#include "methods/episode_record.h"
#include "sim/ycb_shapes.h"

namespace ifl::methods {

EpisodeRecorder::EpisodeRecorder(const EpisodeSpec& spec, std::string_view method,
                                 const llm::Provider& provider, Json options)
    : accounting_(std::make_shared<llm::Accounting>()), start_(std::chrono::steady_clock::now()) {
  IFL_CHECK(spec.instance != nullptr, "an episode needs a task instance");
  const domains::TaskInstance& instance = *spec.instance;
  episode_tag_ = fmt::format("{}/{}/seed{}", method, instance.info().name, spec.seed);
  record_["schema"] = kEpisodeSchema;
  record_["method"] = method;
  record_["task"] = instance.info().name;
  record_["domain"] = instance.info().domain;
  record_["seed"] = spec.seed;
  record_["goal"] = instance.info().goal;
  record_["llm"] = spec.llm_spec;
  record_["model"] = provider.Model();
  record_["options"] = std::move(options);
  record_["initial_state"] = instance.StateText();
  // The truth; when the agents saw a noisy copy (pose noise) that is recorded too.
  const OrderedJson truth = instance.SceneJson();
  const OrderedJson observed = instance.ObservedSceneJson();
  record_["scene"] = Json::parse(truth.dump());
  if (observed != truth) record_["observed_scene"] = Json::parse(observed.dump());
  // Which geometry the YCB objects had: the primitive compounds or the meshes (file, SHA-256,
  // decomposition fidelity per object).
  if (const sim::Scene* scene = instance.ObservedTabletopScene()) {
    for (const sim::SceneObject& o : scene->objects) {
      if (!sim::IsYcb(o.kind)) continue;
      record_["ycb_geometry"] = sim::YcbGeometryRecord(*scene);
      break;
    }
  }
  record_["rounds"] = Json::array();
}

agents::AgentContext EpisodeRecorder::MakeContext(llm::Provider* provider, double temperature) {
  agents::AgentContext context;
  context.provider = provider;
  context.options.temperature = temperature;
  context.options.episode = episode_tag_;
  context.options.accounting = accounting_.get();
  context.log = &exchanges_;
  return context;
}

EpisodeOutcome EpisodeRecorder::Finish(bool success, std::string status, int feedback_rounds,
                                       std::string reason, EpisodeObserver* observer) {
  IFL_CHECK(!finished_, "EpisodeRecorder::Finish called twice");
  finished_ = true;
  EpisodeOutcome outcome;
  outcome.success = success;
  outcome.status = std::move(status);
  outcome.feedback_rounds = feedback_rounds;
  outcome.reason = std::move(reason);
  Json ex = Json::array();
  for (const auto& e : exchanges_) ex.push_back(agents::ToJson(e));
  record_["exchanges"] = std::move(ex);
  record_["tokens"] = accounting_->ToJson();
  record_["timings"] = {
      {"total_seconds",
       std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()}};
  record_["result"] = {{"success", outcome.success},
                       {"status", outcome.status},
                       {"feedback_rounds", outcome.feedback_rounds},
                       {"reason", outcome.reason}};
  outcome.record = std::move(record_);
  if (observer != nullptr) observer->OnResult(outcome);
  return outcome;
}

}  // namespace ifl::methods
