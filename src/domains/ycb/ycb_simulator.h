// The plan simulator of the YCB tasks: the tabletop twin (sim::Twin) plus the grasp source
// through which CCSP draws GraspSampler(object) values (ycb::GraspSampler, judged in the
// initial scene with its own twin state, so draws never disturb a sample in progress).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "domains/ycb/grasp_sampler.h"
#include "sim/simulator.h"
#include "sim/twin.h"

namespace ifl::ycb {

class YcbSimulator final : public sim::PlanSimulator, public sim::GraspSource {
 public:
  explicit YcbSimulator(std::shared_ptr<const sim::TwinModel> model);

  void Reset() override { twin_.Reset(); }
  std::vector<Violation> Step(const Action& action, int index) override {
    return twin_.Step(action, index);
  }
  sim::GraspSource* grasp_source() override { return this; }

  // A holding grasp of `object` (ycb::GraspSampler::Sample with its default tries); the
  // error says why none was found.
  Result<Pose> SampleGrasp(const std::string& object, Rng& rng) override {
    return sampler_.Sample(object, rng);
  }

  const sim::Twin& twin() const { return twin_; }

 private:
  sim::Twin twin_;
  GraspSampler sampler_;
};

}  // namespace ifl::ycb
