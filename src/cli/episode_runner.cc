#include "cli/episode_runner.h"

#include <fmt/core.h>
#include <unistd.h>

#include "ccsp/guided_strategy.h"
#include "cli/commands.h"
#include "cli/episode_report.h"
#include "cli/twin_option.h"
#include "llm/provider_factory.h"
#include "methods/episode_record.h"
#include "methods/text_trace.h"

namespace ifl::cli {

void EpisodeArgs::AddOptions(CLI::App& c) {
  c.add_option("--method", method,
               "planning method: instructflow, instructflow-guided, instructflow-no-planner, "
               "instructflow-no-constraints, proc3s, llm3, cap, cap-gaussian (docs/methods.md)")
      ->capture_default_str();
  c.add_option("--max-rounds", max_rounds, "feedback rounds after round 0")->capture_default_str();
  c.add_option("--reasoning", reasoning,
               "spatial/density reasoning nodes: computed from the state, or llm")
      ->capture_default_str();
  c.add_option("--budget", budget, "CCSP samples per round (0: the task's paper budget)")
      ->capture_default_str();
  c.add_option("--threads", threads, "CCSP worker threads (results do not depend on it)")
      ->capture_default_str();
  c.add_option("--sampler", sampler,
               "CCSP sampler of the InstructFlow methods: rejection, guided (the induced "
               "constraints narrow the domain and reject samples before physics) or cem")
      ->capture_default_str();
  c.add_option("--out", out_dir, "directory of the episode record")->capture_default_str();
  c.add_flag("--no-record", no_record, "do not write the episode record");
  AddPlanarFlag(c, planar);
  c.add_flag("--vision", vision,
             "attach pictures of the initial scene (front, top) to the first prompt of the "
             "planner (InstructFlow) or of PRoC3S (the paper's Table 5)");
  c.add_option("--ycb-dir", ycb_dir,
               "YCB: build objects from the real meshes under this dataset folder");
}

domains::InstanceOptions EpisodeArgs::ToInstanceOptions() const {
  return WithTwin({.ycb_mesh_dir = ycb_dir}, planar);
}

Result<methods::MethodOptions> EpisodeArgs::ToMethodOptions() const {
  methods::MethodOptions o;
  IFL_ASSIGN_OR_RETURN(o.instructflow.reasoning, agents::ParseReasoningMode(reasoning));
  if (max_rounds < 0) {
    return MakeError(ErrorCode::kInvalidArgument, "--max-rounds must be 0 or more");
  }
  o.instructflow.max_feedback_rounds = max_rounds;
  o.instructflow.budget = budget;
  o.instructflow.threads = std::max(1, threads);
  IFL_ASSIGN_OR_RETURN(o.instructflow.sampler, ccsp::ParseSampler(sampler));
  o.instructflow.vision = vision;
  return o;
}

Json EpisodeArgs::ToJson() const {
  return {{"method", method}, {"max_rounds", max_rounds}, {"reasoning", reasoning},
          {"budget", budget}, {"planar", planar},         {"vision", vision}};
}

std::string EpisodeArgs::CommandLineText() const {
  return fmt::format("--method {} --max-rounds {} --reasoning {} --budget {}{}{}", method,
                     max_rounds, reasoning, budget, planar ? " --planar" : "",
                     vision ? " --vision" : "");
}

Status EpisodeArgs::FromJson(const Json& j, std::string_view where) {
  try {
    method = j.value("method", method);
    max_rounds = j.value("max_rounds", max_rounds);
    reasoning = j.value("reasoning", reasoning);
    budget = j.value("budget", budget);
    planar = j.value("planar", planar);
    vision = j.value("vision", vision);
  } catch (const Json::exception& e) {
    return MakeError(ErrorCode::kParse, e.what(), std::string(where));
  }
  return {};
}

int RunEpisodeCommand(const EpisodeArgs& args, const domains::TaskInstance& instance,
                      std::uint64_t seed, const std::string& provider_spec, bool no_cache) {
  auto options = args.ToMethodOptions();
  if (!options) return Fail(options.error().ToString());
  auto method = methods::MakeMethod(args.method, *options);
  if (!method) return Fail(method.error().ToString());
  llm::ProviderOptions provider_options;
  provider_options.cache = !no_cache;
  auto provider = llm::MakeProvider(provider_spec, provider_options);
  if (!provider) return Fail(provider.error().ToString());
  return RunEpisodeCommand(args, instance, seed, provider_spec, **provider);
}

int RunEpisodeCommand(const EpisodeArgs& args, const domains::TaskInstance& instance,
                      std::uint64_t seed, const std::string& provider_spec,
                      llm::Provider& provider) {
  auto options = args.ToMethodOptions();
  if (!options) return Fail(options.error().ToString());
  auto method = methods::MakeMethod(args.method, *options);
  if (!method) return Fail(method.error().ToString());
  program::ProgramRuntime runtime;
  methods::TextTrace trace(stdout, args.progress_bar && isatty(fileno(stdout)) != 0);
  methods::MethodServices services{&provider, &runtime, &trace, {}};
  methods::EpisodeSpec spec{&instance, seed, provider_spec};
  if (const std::string twin = TwinLine(instance.info(), args.planar); !twin.empty()) {
    fmt::print("{}\n", twin);
  }
  if (const std::string geometry = GeometryLine(instance); !geometry.empty()) {
    fmt::print("{}\n", geometry);
  }
  auto outcome = (*method)->RunEpisode(spec, services);
  if (!outcome) return Fail(outcome.error().ToString());
  // The options that change results, as `bench` states them (its store configuration), so
  // `bench import` can check the record against a store's.
  std::string model_spec = provider_spec;
  if (model_spec.starts_with("record:") && model_spec.find('=') != std::string::npos) {
    model_spec = model_spec.substr(model_spec.find('=') + 1);  // record:FILE=SPEC
  }
  outcome->record["run"] = {{"llm", model_spec},        {"max_rounds", args.max_rounds},
                            {"budget", args.budget},    {"reasoning", args.reasoning},
                            {"embodied", !args.planar}, {"ycb_dir", args.ycb_dir},
                            {"vision", args.vision},    {"version", kInstructflowVersion}};
  if (!args.no_record) {
    auto path = methods::WriteEpisodeRecord(outcome->record, args.out_dir);
    if (!path) return Fail(path.error().ToString());
    fmt::print("Episode record: {}\n", path->string());
    const std::filesystem::path html = ReportPathFor(*path);
    if (auto ok = WriteEpisodeReport(outcome->record, html, path->string()); ok) {
      fmt::print("Episode report: {} (open it in a browser)\n", html.string());
    } else {
      // The record is written; a report that cannot be is not worth failing the run for.
      fmt::print(stderr, "instructflow: warning: no episode report: {}\n", ok.error().ToString());
    }
  }
  return outcome->success ? 0 : 1;
}

}  // namespace ifl::cli
