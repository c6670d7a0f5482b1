#include "test_scene.h"

#include "domains/blocks/program_api.h"

namespace ifl::program::testing {

sim::Scene UnstackScene() {
  sim::Scene scene;
  auto add = [&](std::string name, sim::ObjectKind kind, std::string color, double x, double y,
                 double z) {
    scene.objects.push_back({std::move(name),
                             kind,
                             std::move(color),
                             {0.5, 0.5, 0.5, 1.0},
                             Pose::FromXyzRpy(x, y, z, 0.0, 0.0, 0.0)});
  };
  add("object_4", sim::ObjectKind::kBlock, "green", 0.1, -0.5, 0.02);
  add("object_5", sim::ObjectKind::kBlock, "teal", 0.1, -0.5, 0.06);
  add("object_6", sim::ObjectKind::kBlock, "yellow", 0.1, -0.5, 0.10);
  add("object_7", sim::ObjectKind::kBowl, "green", -0.15, -0.6, 0.03);
  add("object_8", sim::ObjectKind::kBlock, "red", -0.1, -0.35, 0.02);
  return scene;
}

domains::ProgramApi UnstackApi() { return blocks::MakeProgramApi(UnstackScene()); }

RuntimeOptions TestOptions() {
  RuntimeOptions options;
  options.limits.start_timeout = std::chrono::milliseconds(60'000);
  options.limits.load_timeout = std::chrono::milliseconds(20'000);
  options.limits.call_timeout = std::chrono::milliseconds(4'000);
  return options;
}

ParameterVector MidParams(const ParameterDomain& domain) {
  ParameterVector out;
  for (const ParameterSpec& spec : domain) {
    if (const auto* c = std::get_if<ContinuousSampler>(&spec.sampler)) {
      out.emplace_back(0.5 * (c->min + c->max));
    } else if (const auto* d = std::get_if<DiscreteSampler>(&spec.sampler)) {
      out.push_back(d->values.front());
    } else {
      out.emplace_back(Pose::Identity());
    }
  }
  return out;
}

}  // namespace ifl::program::testing
