// The overhead of transcript keeping (issue 16's target: ≤ 1 % of episode time). A shipped
// transcript's episode (data/transcripts/NAME.jsonl with the scene and options of its
// .options.json, as `demo` replays it) runs the InstructFlow method end to end (agents, sandbox
// workers, CCSP, the twin) against the replayed answers, either directly (arg 1 = 0) or through
// the record: wrapper that `run` puts around the model by default (arg 1 = 1), which appends
// every answer to a transcript file and writes the options file beside it.
//
// Counters: episode_s (wall time of one episode), transcript_ms (time spent keeping the
// transcript per episode: the record wrapper's calls minus the replayed calls inside it, plus
// the options file), overhead_pct = transcript_ms / episode time. The episode times of the two
// arms give the same ratio with the machine's noise; transcript_ms measures it directly.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include "core/json.h"
#include "domains/task_catalog.h"
#include "llm/record_provider.h"
#include "llm/replay_provider.h"
#include "methods/method_registry.h"
#include "program/python_program.h"

namespace ifl {
namespace {

using Clock = std::chrono::steady_clock;

// Adds the wall time of the wrapped provider's calls to `*seconds`.
class TimedProvider final : public llm::Provider {
 public:
  TimedProvider(std::shared_ptr<llm::Provider> inner, double* seconds)
      : inner_(std::move(inner)), seconds_(seconds) {}
  Result<llm::ChatResponse> Chat(const std::vector<llm::Message>& messages,
                                 const llm::ChatOptions& options) override {
    const auto start = Clock::now();
    auto answer = inner_->Chat(messages, options);
    *seconds_ += std::chrono::duration<double>(Clock::now() - start).count();
    return answer;
  }
  std::string Model() const override { return inner_->Model(); }
  std::string Describe() const override { return inner_->Describe(); }

 private:
  std::shared_ptr<llm::Provider> inner_;
  double* seconds_;
};

const char* const kTranscripts[] = {"unstack-seed0", "tight-row-seed1"};

// Arg 0: the transcript (kTranscripts); arg 1: 0 without, 1 with the kept transcript.
void BM_EpisodeTranscript(benchmark::State& state) {
  const std::string name = kTranscripts[state.range(0)];
  const bool keep = state.range(1) == 1;
  const std::string path = std::string(IFL_SOURCE_DIR) + "/data/transcripts/" + name + ".jsonl";
  auto side = ReadJsonFile(path + ".options.json");
  if (!side) {
    state.SkipWithError(side.error().ToString().c_str());
    return;
  }
  auto entry = domains::LookupEntry((*side)["task"].get<std::string>());
  if (!entry) {
    state.SkipWithError(entry.error().ToString().c_str());
    return;
  }
  auto instance = (*entry)->load((*side)["scene"], path, domains::InstanceOptions{});
  if (!instance) {
    state.SkipWithError(instance.error().ToString().c_str());
    return;
  }
  methods::MethodOptions options;
  options.instructflow.max_feedback_rounds = (*side)["max_rounds"].get<int>();
  options.instructflow.budget = (*side)["budget"].get<std::int64_t>();
  auto method = methods::MakeMethod((*side)["method"].get<std::string>(), options);
  if (!method) {
    state.SkipWithError(method.error().ToString().c_str());
    return;
  }
  const std::filesystem::path kept =
      std::filesystem::temp_directory_path() /
      ("ifl-bench-transcript-" + std::to_string(getpid()) + ".jsonl");
  const std::string options_text = side->dump(2) + "\n";
  program::ProgramRuntime runtime;
  double episode_seconds = 0, outer_seconds = 0, inner_seconds = 0, options_seconds = 0;
  bool success = true;
  for (auto _ : state) {
    state.PauseTiming();
    std::error_code ec;
    std::filesystem::remove(kept, ec);
    auto replay = llm::ReplayProvider::Open(path);
    if (!replay) {
      state.SkipWithError(replay.error().ToString().c_str());
      break;
    }
    std::shared_ptr<llm::Provider> replayed = std::move(*replay);
    std::unique_ptr<llm::Provider> provider;
    if (keep) {
      auto inner = std::make_shared<TimedProvider>(replayed, &inner_seconds);
      provider = std::make_unique<TimedProvider>(std::make_shared<llm::RecordProvider>(inner, kept),
                                                 &outer_seconds);
    } else {
      provider = std::make_unique<TimedProvider>(replayed, &inner_seconds);
    }
    state.ResumeTiming();
    const auto start = Clock::now();
    if (keep) {
      // `run` writes the options file (the method options and the scene) beside the transcript.
      const auto t = Clock::now();
      if (!WriteFileAtomic(kept.string() + ".options.json", options_text)) {
        state.SkipWithError("cannot write the options file");
        break;
      }
      options_seconds += std::chrono::duration<double>(Clock::now() - t).count();
    }
    methods::MethodServices services{provider.get(), &runtime, nullptr, {}};
    methods::EpisodeSpec spec{instance->get(), (*side)["seed"].get<std::uint64_t>(),
                              "replay:" + path};
    auto outcome = (*method)->RunEpisode(spec, services);
    episode_seconds += std::chrono::duration<double>(Clock::now() - start).count();
    if (!outcome) {
      state.SkipWithError(outcome.error().ToString().c_str());
      break;
    }
    success = success && outcome->success;
  }
  std::error_code ec;
  std::filesystem::remove(kept, ec);
  std::filesystem::remove(kept.string() + ".options.json", ec);
  const double n = static_cast<double>(state.iterations());
  const double transcript = keep ? (outer_seconds - inner_seconds + options_seconds) / n : 0.0;
  state.SetLabel(name + (keep ? " with transcript" : " without transcript") +
                 (success ? "" : " (episode failed)"));
  state.counters["episode_s"] = episode_seconds / n;
  state.counters["model_ms"] = 1e3 * inner_seconds / n;
  state.counters["transcript_ms"] = 1e3 * transcript;
  state.counters["overhead_pct"] = 100.0 * transcript / (episode_seconds / n);
}
BENCHMARK(BM_EpisodeTranscript)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kSecond)
    ->Iterations(3)
    ->UseRealTime();

}  // namespace
}  // namespace ifl

BENCHMARK_MAIN();
