#include "ccsp/ccsp_solver.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "ccsp/batch_sizer.h"
#include "ccsp/guided_strategy.h"
#include "ccsp/outcome_aggregator.h"
#include "ccsp/parameter_sampling.h"
#include "ccsp/rejection_strategy.h"
#include "constraints/printer.h"
#include "core/check.h"
#include "program/program_error.h"

namespace ifl::ccsp {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

struct Worker {
  std::unique_ptr<sim::PlanSimulator> simulator;
  std::unique_ptr<program::Grounder> grounder;
  double ground_seconds = 0.0;
  double simulate_seconds = 0.0;
  std::int64_t evaluated = 0;
  std::int64_t batches = 0;
};

Status ValidateOptions(const CcspOptions& o) {
  if (o.budget <= 0) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("budget must be positive, got {}", o.budget));
  }
  if (o.threads <= 0) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("threads must be positive, got {}", o.threads));
  }
  if (o.ground_batch < 0) {
    return MakeError(
        ErrorCode::kInvalidArgument,
        fmt::format("ground_batch must not be negative (0: adaptive), got {}", o.ground_batch));
  }
  if (o.max_consecutive_timeouts < 0 || !(o.round_seconds >= 0.0)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "max_consecutive_timeouts and round_seconds must not be negative");
  }
  if (o.progress_every < 0 || o.top_k < 0) {
    return MakeError(ErrorCode::kInvalidArgument, "progress_every and top_k must not be negative");
  }
  return {};
}

int WorkerCount(const CcspOptions& o) {
  const std::int64_t batches =
      o.ground_batch > 0 ? (o.budget + o.ground_batch - 1) / o.ground_batch : o.budget;
  return static_cast<int>(std::min<std::int64_t>(o.threads, batches));
}

Result<std::vector<Worker>> MakeWorkers(const CcspProblem& problem, int count, bool need_grounder) {
  if (!problem.make_simulator) {
    return MakeError(ErrorCode::kInvalidArgument, "CCSP needs a simulator factory");
  }
  if (need_grounder && !problem.make_grounder) {
    return MakeError(ErrorCode::kInvalidArgument, "this strategy needs a grounder factory");
  }
  std::vector<Worker> workers(static_cast<std::size_t>(count));
  for (Worker& w : workers) {
    w.simulator = problem.make_simulator();
    if (!w.simulator) return MakeError(ErrorCode::kInternal, "the simulator factory returned null");
    if (need_grounder) {
      w.grounder = problem.make_grounder();
      if (!w.grounder) return MakeError(ErrorCode::kInternal, "the grounder factory returned null");
    }
  }
  return workers;
}

// EvaluatePlan, except that a grasp the grasp source could not draw makes the first step using
// it infeasible (steps before it are still simulated: the first violating step is reported).
SampleOutcome EvaluateProposal(sim::PlanSimulator& simulator, Proposal& p,
                               bool reject_empty_plans) {
  Plan& plan = *p.plan;
  int cut = -1;
  const GraspDrawFailure* failure = nullptr;
  for (const GraspDrawFailure& f : p.grasp_failures) {
    const int s = PlanStepUsingPose(plan, std::get<Pose>(p.values[f.parameter]));
    if (s >= 0 && (cut < 0 || s < cut)) {
      cut = s;
      failure = &f;
    }
  }
  if (failure == nullptr || (plan.empty() && reject_empty_plans)) {
    return EvaluatePlan(simulator, std::move(plan), reject_empty_plans);
  }
  const Action used = plan[static_cast<std::size_t>(cut)];
  plan.resize(static_cast<std::size_t>(cut));
  SampleOutcome o = EvaluatePlan(simulator, std::move(plan), false);
  if (o.status == SampleStatus::kViolation) return o;
  o.status = SampleStatus::kViolation;
  o.failing_step = cut;
  o.failing_action = used.name;
  o.violations = {failure->violation};
  o.plan.clear();
  return o;
}

Status CheckGraspSources(const SamplingStrategy& strategy, const std::vector<Worker>& workers) {
  if (!strategy.needs_grasp_source()) return {};
  for (const Worker& w : workers) {
    if (w.simulator->grasp_source() == nullptr) {
      return MakeError(ErrorCode::kInvalidArgument,
                       "gen_domain uses GraspSampler(object), but this domain's simulator has no "
                       "grasp sampler");
    }
  }
  return {};
}

// The shared state of one run. Claims hand out sample indices in increasing order; `best`
// is the lowest feasible index seen so far (budget when none).
class Run {
 public:
  Run(const SamplingStrategy& strategy, const CcspOptions& options, int threads)
      : strategy_(strategy),
        options_(options),
        threads_(threads),
        outcomes_(static_cast<std::size_t>(options.budget)),
        best_(options.budget),
        cut_(options.budget),
        timed_out_(options.max_consecutive_timeouts > 0 ? std::size_t(options.budget) : 0),
        progress_every_(options.progress_every > 0
                            ? options.progress_every
                            : std::max<std::int64_t>(1, options.budget / 100)),
        deadline_(options.round_seconds > 0.0
                      ? Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(options.round_seconds))
                      : Clock::time_point::max()) {}

  void Work(Worker& w) {
    const SeedBase seeds{options_.episode_seed, options_.round};
    const bool stop = options_.stop_at_first_feasible;
    BatchSizer sizer(options_.ground_batch,
                     w.grounder != nullptr ? w.grounder->cost() : std::nullopt);
    while (true) {
      if (Clock::now() >= deadline_) {
        out_of_time_.store(true);
        return;
      }
      const int batch = sizer.Next(options_.budget - next_.load(), threads_);
      const std::int64_t first = next_.fetch_add(batch);
      if (first >= options_.budget) return;
      // every later claim is higher still, and nothing above `best` (or the end of a run of
      // timeouts) is ever counted
      if (stop && first > best_.load()) return;
      if (first > cut_.load()) return;
      const std::int64_t count = std::min<std::int64_t>(batch, options_.budget - first);
      ++w.batches;
      const Clock::time_point t0 = Clock::now();
      std::vector<Proposal> proposals =
          strategy_.Propose(first, count, seeds, w.grounder.get(), w.simulator->grasp_source());
      const Clock::time_point t1 = Clock::now();
      w.ground_seconds += Seconds(t0, t1);
      IFL_CHECK(static_cast<std::int64_t>(proposals.size()) == count,
                "strategy returned {} proposals for {} samples", proposals.size(), count);
      double simulated_seconds = 0.0;
      std::int64_t simulated = 0;
      for (std::int64_t k = 0; k < count; ++k) {
        const std::int64_t i = first + k;
        if ((stop && i > best_.load()) || i > cut_.load()) break;
        Proposal& p = proposals[static_cast<std::size_t>(k)];
        SampleOutcome o;
        bool timed_out = false;
        if (!p.plan) {
          o.status = SampleStatus::kProgramError;
          o.error = p.plan.error().ToString();
          const program::ProgramErrorKind kind = program::KindOf(p.plan.error());
          timed_out = kind == program::ProgramErrorKind::kTimeout ||
                      kind == program::ProgramErrorKind::kMemory;
        } else {
          const Clock::time_point s0 = Clock::now();
          Plan kept;
          if (options_.keep_samples) kept = *p.plan;
          o = EvaluateProposal(*w.simulator, p, options_.reject_empty_plans);
          const double s = Seconds(s0, Clock::now());
          w.simulate_seconds += s;
          simulated_seconds += s;
          ++simulated;
          if (options_.keep_samples && o.status != SampleStatus::kFeasible)
            o.plan = std::move(kept);
        }
        o.values = std::move(p.values);
        o.redraws = p.redraws;
        const bool feasible = o.status == SampleStatus::kFeasible;
        outcomes_[static_cast<std::size_t>(i)] = std::move(o);
        ++w.evaluated;
        if (feasible) LowerTo(best_, i);
        if (timed_out) MarkTimeout(i);
        if (options_.on_progress) Report(completed_.fetch_add(1) + 1);
      }
      sizer.Record(w.grounder != nullptr ? w.grounder->cost() : std::nullopt, simulated_seconds,
                   simulated);
    }
  }

  std::int64_t best() const { return best_.load(); }
  // The last sample of the first run of max_consecutive_timeouts timeouts (budget: none).
  std::int64_t cut() const { return cut_.load(); }
  std::int64_t claimed() const { return std::min(next_.load(), options_.budget); }
  bool out_of_time() const { return out_of_time_.load(); }
  std::vector<SampleOutcome>& outcomes() { return outcomes_; }

  void ReportFinal(std::int64_t counted, bool feasible) {
    if (!options_.on_progress) return;
    std::lock_guard lock(progress_mutex_);
    options_.on_progress(CcspProgress{counted, options_.budget, feasible, true});
  }

 private:
  static void LowerTo(std::atomic<std::int64_t>& v, std::int64_t i) {
    std::int64_t cur = v.load();
    while (i < cur && !v.compare_exchange_weak(cur, i)) {
    }
  }

  // Sample i timed out: if it completes a run of K flagged samples, the first K-window of that
  // run ends the counted samples. Flags are sequentially consistent, so of two neighbours
  // flagged at once at least one sees the other, and the writer of a window's last flag sees
  // the whole window: the final cut is the end of the lowest window whatever the thread count.
  void MarkTimeout(std::int64_t i) {
    const int k = options_.max_consecutive_timeouts;
    if (k <= 0) return;
    timed_out_[std::size_t(i)].store(true);
    std::int64_t lo = i;
    while (lo > 0 && timed_out_[std::size_t(lo - 1)].load()) --lo;
    std::int64_t hi = i;
    while (hi + 1 < options_.budget && timed_out_[std::size_t(hi + 1)].load()) ++hi;
    if (hi - lo + 1 >= k) LowerTo(cut_, lo + k - 1);
  }

  void Report(std::int64_t completed) {
    if (!options_.on_progress || completed % progress_every_ != 0) return;
    std::lock_guard lock(progress_mutex_);
    if (completed <= last_reported_) return;  // keep the reported count monotonic
    last_reported_ = completed;
    options_.on_progress(
        CcspProgress{completed, options_.budget, best_.load() < options_.budget, false});
  }

  const SamplingStrategy& strategy_;
  const CcspOptions& options_;
  const int threads_;
  std::vector<SampleOutcome> outcomes_;  // slot i is written by the one worker that claimed i
  std::atomic<std::int64_t> next_{0};
  std::atomic<std::int64_t> best_;
  std::atomic<std::int64_t> cut_;
  std::vector<std::atomic<bool>> timed_out_;
  std::atomic<bool> out_of_time_{false};
  std::atomic<std::int64_t> completed_{0};
  const std::int64_t progress_every_;
  std::mutex progress_mutex_;
  std::int64_t last_reported_ = 0;
  const Clock::time_point deadline_;
};

double MeanGroundSeconds(const std::vector<Worker>& workers, std::int64_t samples) {
  double total = 0.0;
  for (const Worker& w : workers) total += w.ground_seconds;
  return samples > 0 ? total / double(samples) : 0.0;
}

Result<CcspResult> Execute(const SamplingStrategy& strategy, std::vector<Worker>& workers,
                           const CcspOptions& options) {
  const Clock::time_point start = Clock::now();
  Run run(strategy, options, static_cast<int>(workers.size()));
  if (workers.size() == 1) {
    run.Work(workers[0]);
  } else {
    std::vector<std::jthread> threads;
    threads.reserve(workers.size());
    for (Worker& w : workers) threads.emplace_back([&run, &w] { run.Work(w); });
  }  // jthreads join here

  CcspResult r;
  r.strategy = std::string(strategy.name());
  r.budget = options.budget;
  r.parameters = strategy.parameters();
  const std::int64_t cut = run.cut();
  const std::int64_t claimed = run.claimed();
  // Without a stop every sample below `end` was evaluated.
  std::int64_t end = options.budget;
  if (cut < end) end = cut + 1;
  if (run.out_of_time() && claimed < end) end = claimed;
  const std::int64_t best = run.best() < end ? run.best() : options.budget;
  r.feasible = best < options.budget;
  r.samples_used = (r.feasible && options.stop_at_first_feasible) ? best + 1 : end;
  std::vector<SampleOutcome>& outcomes = run.outcomes();
  if (r.feasible) {
    SampleOutcome& s = outcomes[static_cast<std::size_t>(best)];
    r.solution_index = best;
    r.plan = s.plan;
    r.values = s.values;
  }
  Aggregate agg = AggregateOutcomes(
      std::span<const SampleOutcome>(outcomes.data(), static_cast<std::size_t>(r.samples_used)),
      r.parameters, options.top_k);
  r.modes = std::move(agg.modes);
  r.statistics = std::move(agg.statistics);
  if (!r.feasible && end < options.budget) {
    if (cut + 1 == end) {
      r.stopped = fmt::format(
          "The sampler stopped after sample {}: gen_plan exceeded its time or memory limit on {} "
          "consecutive samples ({} to {}), so it would on the rest of the {} samples too. Make "
          "gen_plan return quickly: no unbounded loops, no large allocations.",
          cut, options.max_consecutive_timeouts, cut - options.max_consecutive_timeouts + 1, cut,
          options.budget);
    } else {
      r.stopped = fmt::format(
          "The sampler stopped after {} of {} samples: the round's wall-clock budget of {} s ran "
          "out (gen_plan took {:.2f} s per call on average). Make gen_plan faster.",
          end, options.budget, options.round_seconds, MeanGroundSeconds(workers, end));
    }
  }
  for (std::int64_t i = 0; i < r.samples_used; ++i) {
    r.redraws += outcomes[static_cast<std::size_t>(i)].redraws;
  }
  if (options.keep_samples) {
    r.samples.assign(std::make_move_iterator(outcomes.begin()),
                     std::make_move_iterator(outcomes.begin() + r.samples_used));
  }

  r.timing.threads = static_cast<int>(workers.size());
  for (const Worker& w : workers) {
    r.timing.ground_seconds += w.ground_seconds;
    r.timing.simulate_seconds += w.simulate_seconds;
    r.timing.samples_evaluated += w.evaluated;
    r.timing.batches += w.batches;
  }
  r.timing.total_seconds = Seconds(start, Clock::now());
  run.ReportFinal(r.samples_used, r.feasible);
  return r;
}

Json GuidanceJson(const GuidedDomain& g) {
  Json narrowed = Json::array();
  for (const Narrowing& n : g.narrowed) {
    narrowed.push_back({{"parameter", n.parameter},
                        {"from", {n.from_min, n.from_max}},
                        {"to", {n.to_min, n.to_max}},
                        {"constraint", n.constraint}});
  }
  Json checks = Json::array();
  for (const constraints::Formula& f : g.checks) checks.push_back(constraints::Print(f.body));
  return {{"narrowed", narrowed}, {"ignored", g.ignored}, {"checks", checks}};
}

// The domain every grounder reports (they must agree), validated.
Result<program::ParameterDomain> CommonDomain(const std::vector<Worker>& workers) {
  const program::ParameterDomain& domain = workers[0].grounder->domain();
  IFL_TRY(ValidateDomain(domain));
  for (const Worker& w : workers) {
    if (!(w.grounder->domain() == domain)) {
      return MakeError(ErrorCode::kInternal, "grounder workers report different domains");
    }
  }
  return domain;
}

// The cross-entropy method: generations of cem_generation samples (global indices continue
// across generations); generation 0 draws from the narrowed domain (or a fit of the kept
// passing values), generation g+1 from a fit of generation g's elite. Stops at the first
// generation with a feasible sample; the result counts every sample up to that one.
Result<CcspResult> RunCem(const program::ParameterDomain& domain, std::vector<Worker>& workers,
                          const CcspOptions& options) {
  const GuidanceOptions& gd = options.guidance;
  const std::int64_t gen = gd.cem_generation > 0
                               ? gd.cem_generation
                               : std::clamp<std::int64_t>(options.budget / 8, 16, 128);
  std::optional<Fitted> fit;
  if (!gd.keep.empty()) fit = FitValues(NarrowDomain(domain, gd).domain, gd.keep);
  if (!fit) fit = Fitted(domain.size());  // uniform in the narrowed domain
  std::vector<SampleOutcome> all;
  CcspResult out;
  std::int64_t offset = 0;
  int generations = 0;
  while (offset < options.budget) {
    const GuidedStrategy strategy(domain, gd, fit, offset);
    CcspOptions o = options;
    o.budget = std::min(gen, options.budget - offset);
    o.stop_at_first_feasible = true;
    o.keep_samples = true;
    o.on_progress = nullptr;
    IFL_ASSIGN_OR_RETURN(CcspResult r, Execute(strategy, workers, o));
    ++generations;
    if (out.guidance.is_null()) out.guidance = GuidanceJson(strategy.guided());
    out.timing.total_seconds += r.timing.total_seconds;
    out.timing.ground_seconds += r.timing.ground_seconds;
    out.timing.simulate_seconds += r.timing.simulate_seconds;
    out.timing.samples_evaluated += r.timing.samples_evaluated;
    out.timing.batches += r.timing.batches;
    out.redraws += r.redraws;
    out.parameters = r.parameters;
    if (r.feasible) {
      out.feasible = true;
      out.solution_index = offset + *r.solution_index;
      out.plan = r.plan;
      out.values = r.values;
    }
    const Fitted next = FitElites(strategy.guided().domain, r.samples, gd.cem_elite_fraction);
    for (SampleOutcome& s : r.samples) all.push_back(std::move(s));
    offset += o.budget;
    if (out.feasible) break;
    fit = next;
  }
  out.strategy = "cem";
  out.budget = options.budget;
  out.generations = generations;
  out.samples_used = static_cast<std::int64_t>(all.size());
  out.timing.threads = static_cast<int>(workers.size());
  Aggregate agg = AggregateOutcomes(all, out.parameters, options.top_k);
  out.modes = std::move(agg.modes);
  out.statistics = std::move(agg.statistics);
  if (options.keep_samples) out.samples = std::move(all);
  if (options.on_progress) {
    options.on_progress(CcspProgress{out.samples_used, options.budget, out.feasible, true});
  }
  return out;
}

}  // namespace

SampleOutcome EvaluatePlan(sim::PlanSimulator& simulator, Plan plan, bool reject_empty_plans) {
  SampleOutcome o;
  if (plan.empty() && reject_empty_plans) {
    o.status = SampleStatus::kEmptyPlan;
    return o;
  }
  simulator.Reset();
  for (std::size_t s = 0; s < plan.size(); ++s) {
    std::vector<Violation> v = simulator.Step(plan[s], static_cast<int>(s));
    if (!v.empty()) {
      o.status = SampleStatus::kViolation;
      o.failing_step = static_cast<int>(s);
      o.failing_action = plan[s].name;
      o.violations = std::move(v);
      return o;
    }
  }
  o.status = SampleStatus::kFeasible;
  o.plan = std::move(plan);
  return o;
}

Result<CcspResult> RunStrategy(const SamplingStrategy& strategy, const CcspProblem& problem,
                               const CcspOptions& options) {
  IFL_TRY(ValidateOptions(options));
  IFL_ASSIGN_OR_RETURN(std::vector<Worker> workers,
                       MakeWorkers(problem, WorkerCount(options), strategy.needs_grounder()));
  IFL_TRY(CheckGraspSources(strategy, workers));
  return Execute(strategy, workers, options);
}

Result<CcspResult> SolveCcsp(const CcspProblem& problem, const CcspOptions& options) {
  IFL_TRY(ValidateOptions(options));
  switch (options.strategy) {
    case StrategyKind::kRejection: {
      IFL_ASSIGN_OR_RETURN(std::vector<Worker> workers,
                           MakeWorkers(problem, WorkerCount(options), true));
      IFL_ASSIGN_OR_RETURN(const program::ParameterDomain domain, CommonDomain(workers));
      const RejectionStrategy strategy(domain);
      IFL_TRY(CheckGraspSources(strategy, workers));
      return Execute(strategy, workers, options);
    }
    case StrategyKind::kGuided:
    case StrategyKind::kCem: {
      IFL_ASSIGN_OR_RETURN(std::vector<Worker> workers,
                           MakeWorkers(problem, WorkerCount(options), true));
      IFL_ASSIGN_OR_RETURN(const program::ParameterDomain domain, CommonDomain(workers));
      if (options.guidance.max_redraws < 0 || !(options.guidance.cem_elite_fraction > 0.0) ||
          options.guidance.cem_elite_fraction > 1.0 || options.guidance.cem_generation < 0) {
        return MakeError(ErrorCode::kInvalidArgument,
                         "guidance: max_redraws and cem_generation must not be negative, the "
                         "elite fraction must be in (0, 1]");
      }
      if (options.strategy == StrategyKind::kCem) {
        IFL_TRY(CheckGraspSources(RejectionStrategy(domain), workers));
        return RunCem(domain, workers, options);
      }
      const GuidedStrategy strategy(domain, options.guidance);
      IFL_TRY(CheckGraspSources(strategy, workers));
      IFL_ASSIGN_OR_RETURN(CcspResult r, Execute(strategy, workers, options));
      r.guidance = GuidanceJson(strategy.guided());
      return r;
    }
    case StrategyKind::kGaussian: {
      if (!problem.base_plan) {
        return MakeError(ErrorCode::kInvalidArgument, "the Gaussian strategy needs a base plan");
      }
      const GaussianOptions& g = options.gaussian;
      if (!(g.max_relative_noise >= 0.0) || !(g.length_scale >= 0.0) || !(g.angle_scale >= 0.0)) {
        return MakeError(ErrorCode::kInvalidArgument,
                         "Gaussian noise scales must be non-negative numbers");
      }
      const GaussianStrategy strategy(*problem.base_plan, g, options.budget);
      IFL_ASSIGN_OR_RETURN(std::vector<Worker> workers,
                           MakeWorkers(problem, WorkerCount(options), false));
      return Execute(strategy, workers, options);
    }
  }
  return MakeError(ErrorCode::kInvalidArgument, "unknown CCSP strategy");
}

}  // namespace ifl::ccsp
