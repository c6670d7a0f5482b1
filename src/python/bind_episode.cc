// run_episode(scene, model): one episode of a planning method (methods/method_registry.h)
// with a model that is either a Python callable (PyProvider) or a provider spec as on the
// CLI (openai:..., replay:FILE, ...); the calls of `instructflow run`. Every program the model
// writes runs in the sandbox runtime (instructflow-worker processes). The GIL is released for
// the whole episode and taken only to call the model callable.
#include <fmt/core.h>
#include <pybind11/stl.h>

#include "agents/planner.h"
#include "ccsp/guided_strategy.h"
#include "llm/accounting.h"
#include "llm/provider_factory.h"
#include "methods/episode_record.h"
#include "methods/method_registry.h"
#include "python/bindings.h"
#include "python/errors.h"
#include "python/json_convert.h"
#include "python/py_provider.h"
#include "python/runtime_options.h"

namespace ifl::python {

namespace {

struct EpisodeArgs {
  std::uint64_t seed = 1;
  std::string method = "instructflow";
  int max_rounds = 5;
  std::string reasoning = "computed";
  std::int64_t budget = 0;
  int threads = 1;
  double temperature = 0.0;
  bool cache = true;
  std::string out_dir;  // empty: no record file
  std::string sampler = "rejection";  // the InstructFlow methods' CCSP sampler
};

methods::MethodOptions ToMethodOptions(const EpisodeArgs& args) {
  methods::MethodOptions o;
  o.instructflow.reasoning = Unwrap(agents::ParseReasoningMode(args.reasoning));
  if (args.max_rounds < 0) {
    RaiseInvalid("max_rounds must be 0 or more");
  }
  if (args.threads < 1) {
    RaiseInvalid(fmt::format("threads must be >= 1, got {}", args.threads));
  }
  if (args.budget < 0) {
    RaiseInvalid(fmt::format("budget must be >= 0, got {}", args.budget));
  }
  o.instructflow.max_feedback_rounds = args.max_rounds;
  o.instructflow.budget = args.budget;
  o.instructflow.threads = args.threads;
  o.instructflow.temperature = args.temperature;
  auto sampler = ccsp::ParseSampler(args.sampler);
  if (!sampler) RaiseInvalid("sampler: " + sampler.error().message);
  o.instructflow.sampler = *sampler;
  return o;
}

py::object RunEpisode(const SceneHandle& scene, py::object model, const std::string& model_name,
                      const EpisodeArgs& args) {
  std::unique_ptr<methods::Method> method =
      Unwrap(methods::MakeMethod(args.method, ToMethodOptions(args)));

  std::shared_ptr<PyProvider> callable;
  std::shared_ptr<llm::Provider> provider;
  std::string spec;
  if (py::isinstance<py::str>(model)) {
    spec = model.cast<std::string>();
    llm::ProviderOptions options;
    options.cache = args.cache;
    py::gil_scoped_release nogil;
    provider = Unwrap(llm::MakeProvider(spec, options));
  } else if (PyCallable_Check(model.ptr()) != 0) {
    callable =
        std::make_shared<PyProvider>(model, model_name.empty() ? CallableName(model) : model_name);
    spec = callable->Describe();
    provider = std::make_shared<llm::AccountedProvider>(callable, nullptr);
  } else {
    RaiseInvalid(
        "model must be a callable model(messages, options) -> str or a provider spec "
        "string (openai:MODEL[@URL], replay:FILE, record:FILE=SPEC, exchange:DIR, "
        "command:CMD)");
  }

  Result<methods::EpisodeOutcome> outcome;
  Result<std::filesystem::path> path = std::filesystem::path();
  {
    py::gil_scoped_release nogil;
    program::ProgramRuntime runtime(PythonRuntimeOptions());
    methods::MethodServices services{provider.get(), &runtime, nullptr, {}};
    methods::EpisodeSpec episode{scene.instance.get(), args.seed, spec};
    outcome = method->RunEpisode(episode, services);
    if (outcome && !args.out_dir.empty()) {
      path = methods::WriteEpisodeRecord(outcome->record, args.out_dir);
    }
  }
  if (callable) {
    if (auto interrupt = callable->TakeInterrupt()) throw std::move(*interrupt);
  }
  methods::EpisodeOutcome done = Unwrap(std::move(outcome));
  std::filesystem::path written = Unwrap(std::move(path));
  Json out{{"task", scene.instance->info().name},
           {"method", std::string(method->Name())},
           {"seed", args.seed},
           {"model", spec},
           {"success", done.success},
           {"status", done.status},
           {"feedback_rounds", done.feedback_rounds},
           {"reason", done.reason},
           {"record", done.record},
           {"record_path", written.empty() ? Json(nullptr) : Json(written.string())}};
  return ToPython(out);
}

}  // namespace

void BindEpisode(py::module_& m) {
  m.def(
      "run_episode",
      [](const SceneHandle& scene, py::object model, const std::string& model_name,
         std::uint64_t seed, const std::string& method, int max_rounds,
         const std::string& reasoning, std::int64_t budget, int threads, double temperature,
         bool cache, const std::string& out_dir, const std::string& sampler) {
        return RunEpisode(scene, std::move(model), model_name,
                          EpisodeArgs{.seed = seed,
                                      .method = method,
                                      .max_rounds = max_rounds,
                                      .reasoning = reasoning,
                                      .budget = budget,
                                      .threads = threads,
                                      .temperature = temperature,
                                      .cache = cache,
                                      .out_dir = out_dir,
                                      .sampler = sampler});
      },
      py::arg("scene"), py::arg("model"), py::arg("model_name"), py::arg("seed"), py::arg("method"),
      py::arg("max_rounds"), py::arg("reasoning"), py::arg("budget"), py::arg("threads"),
      py::arg("temperature"), py::arg("cache"), py::arg("out_dir"), py::arg("sampler"),
      "Runs one episode (see instructflow.run_episode).");
  m.def(
      "methods", [] { return methods::MethodNames(); }, "The planning methods' names.");
}

}  // namespace ifl::python
