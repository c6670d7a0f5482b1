#include "program/python_program.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/check.h"
#include "program/ground_batch.h"
#include "program/worker_reply.h"

namespace ifl::program {

namespace {

using Clock = std::chrono::steady_clock;

ProgramError MakeProgramError(ProgramErrorKind kind, std::string message) {
  return ProgramError{kind, std::move(message), {}, 0};
}

ProgramError FromWorkerFailure(const WorkerFailure& f, const SandboxLimits& limits, bool loading) {
  switch (f.what) {
    case WorkerFailure::What::kTimeout: {
      const auto ms = loading ? limits.load_timeout.count() : limits.call_timeout.count();
      return MakeProgramError(
          ProgramErrorKind::kTimeout,
          fmt::format("TimeoutError: {} did not finish within {} ms (wall clock); it was stopped",
                      loading ? "loading the program (module code and gen_domain)" : "gen_plan",
                      ms));
    }
    case WorkerFailure::What::kDied:
      return MakeProgramError(ProgramErrorKind::kCrashed,
                              "the program crashed the Python process (" + f.message +
                                  "), e.g. by unbounded recursion or os._exit()");
    case WorkerFailure::What::kProtocol:
      return MakeProgramError(ProgramErrorKind::kCrashed,
                              "the program corrupted the sandbox's output: " + f.message);
  }
  return MakeProgramError(ProgramErrorKind::kInternal, f.message);
}

}  // namespace

// ---- ProgramRuntime --------------------------------------------------------------------------

ProgramRuntime::ProgramRuntime(RuntimeOptions options) : options_(std::move(options)) {}

ProgramRuntime::~ProgramRuntime() = default;

std::shared_ptr<WorkerZygote> ProgramRuntime::zygote() const {
  std::lock_guard lock(mutex_);
  return zygote_;
}

pid_t ProgramRuntime::spare_pid() const {
  std::lock_guard lock(mutex_);
  return spare_ != nullptr ? spare_->pid() : -1;
}

ProgramResult<std::unique_ptr<WorkerProcess>> ProgramRuntime::TakeWorker() {
  std::lock_guard lock(mutex_);
  if (options_.worker.empty()) {
    auto found = FindWorkerExecutable();
    if (!found) {
      return std::unexpected(MakeProgramError(ProgramErrorKind::kInternal, found.error().message));
    }
    options_.worker = *found;
  }
  if (options_.start == WorkerStart::kZygote && zygote_ == nullptr) {
    zygote_ = std::make_shared<WorkerZygote>(options_.worker, options_.limits.start_timeout);
  }
  std::unique_ptr<WorkerProcess> worker = std::move(spare_);
  if (worker == nullptr || !worker->alive()) {
    worker = std::make_unique<WorkerProcess>(options_.worker, options_.limits, zygote_);
    if (Status s = worker->Spawn(); !s) {
      return std::unexpected(MakeProgramError(ProgramErrorKind::kInternal, s.error().message));
    }
  }
  if (options_.keep_spare_worker) {
    spare_ = std::make_unique<WorkerProcess>(options_.worker, options_.limits, zygote_);
    if (!spare_->Spawn()) spare_.reset();
  }
  return worker;
}

ProgramResult<std::unique_ptr<PythonProgram>> ProgramRuntime::Load(std::string_view reply,
                                                                   const domains::ProgramApi& api) {
  auto extracted = ExtractProgramCode(reply);
  if (!extracted) {
    return std::unexpected(MakeProgramError(ProgramErrorKind::kNoCode, extracted.error().message));
  }
  return LoadCode(std::move(extracted->code), api, std::move(extracted->note));
}

ProgramResult<std::unique_ptr<PythonProgram>> ProgramRuntime::LoadCode(
    std::string code, const domains::ProgramApi& api, std::string note) {
  if (code.size() > kMaxProgramBytes) {
    return std::unexpected(MakeProgramError(
        ProgramErrorKind::kInvalid, fmt::format("the program is {} bytes long; the limit is {}",
                                                code.size(), kMaxProgramBytes)));
  }
  auto worker = TakeWorker();
  if (!worker) return std::unexpected(worker.error());
  std::unique_ptr<PythonProgram> program(new PythonProgram());
  program->executable_ = options_.worker;
  program->limits_ = options_.limits;
  {
    std::lock_guard lock(mutex_);
    program->zygote_ = zygote_;
  }
  program->api_ = api;
  program->code_ = std::move(code);
  program->note_ = std::move(note);
  program->worker_ = std::move(*worker);
  if (auto loaded = program->Reload(); !loaded) return std::unexpected(loaded.error());
  return program;
}

// ---- PythonProgram ---------------------------------------------------------------------------

PythonProgram::~PythonProgram() = default;

ProgramResult<void> PythonProgram::Reload() {
  if (worker_ == nullptr) worker_ = std::make_unique<WorkerProcess>(executable_, limits_, zygote_);
  if (!worker_->alive()) {
    if (Status s = worker_->Spawn(); !s) {
      return std::unexpected(MakeProgramError(ProgramErrorKind::kInternal, s.error().message));
    }
  }
  if (Status s = worker_->WaitReady(); !s) {
    return std::unexpected(MakeProgramError(ProgramErrorKind::kInternal, s.error().message));
  }
  Json request{
      {"op", "load"}, {"api", api_.python_source}, {"state", api_.initial_state}, {"code", code_}};
  auto response = worker_->Request(std::move(request), limits_.load_timeout);
  if (!response) {
    return std::unexpected(FromWorkerFailure(response.error(), limits_, /*loading=*/true));
  }
  const Json& r = *response;
  load_output_ = ReplyText(r, "stdout");
  if (!ReplyOk(r)) {
    worker_->Kill();  // a failed load leaves nothing worth keeping
    return std::unexpected(ErrorFromJson(r.contains("error") ? r["error"] : Json()));
  }
  auto domain = DomainFromJson(r.contains("domain") ? r["domain"] : Json());
  if (!domain) {
    worker_->Kill();
    return std::unexpected(domain.error());
  }
  domain_ = std::move(*domain);
  return {};
}

ProgramResult<Plan> PythonProgram::GroundDetailed(const ParameterVector& params,
                                                  std::uint64_t call_seed) {
  auto out = GroundBatchDetailed({params}, {call_seed});
  return std::move(out.front());
}

std::vector<ProgramResult<Plan>> PythonProgram::GroundBatchDetailed(
    const std::vector<ParameterVector>& params, const std::vector<std::uint64_t>& seeds) {
  IFL_CHECK(params.size() == seeds.size(), "GroundBatch: {} parameter vectors but {} seeds",
            params.size(), seeds.size());
  std::lock_guard lock(mutex_);
  const std::size_t n = params.size();
  std::vector<ProgramResult<Plan>> out(
      n, std::unexpected(MakeProgramError(ProgramErrorKind::kInternal, "not run")));
  for (std::size_t i = 0; i < n; ++i) {
    if (params[i].size() != domain_.size()) {
      out[i] = std::unexpected(MakeProgramError(
          ProgramErrorKind::kInternal,
          fmt::format("expected {} parameters, got {}", domain_.size(), params[i].size())));
    }
  }
  // Calls still to run; a call that hangs or kills the worker is answered alone and the
  // others (including those whose answers died with the worker) are sent again.
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < n; ++i) {
    if (params[i].size() == domain_.size()) pending.push_back(i);
  }
  int replaced = 0;
  flat::Writer request_bytes;
  while (!pending.empty()) {
    if (!worker_ || !worker_->ready()) {
      if (replaced > kMaxReplacementsPerBatch) break;
      if (auto r = Reload(); !r) {
        for (std::size_t i : pending) out[i] = std::unexpected(r.error());
        return out;
      }
    }
    const auto started = Clock::now();
    request_bytes.Clear();
    EncodeGroundRequest(pending, params, seeds, domain_.size(), request_bytes);
    // The per-call deadline applies inside the batch; the total bound is only a backstop.
    const auto total = limits_.call_timeout * static_cast<int>(pending.size() + 1);
    const auto sent = Clock::now();
    auto response = worker_->Request(Json{{"op", "ground"}}, request_bytes.data(), total);
    const auto received = Clock::now();
    std::optional<WorkerFailure> failure;
    if (!response) failure = std::move(response.error());
    if (!failure && !ReplyOk(response->header)) {
      const Json& r = response->header;
      if (r.contains("error")) {
        const ProgramError e = ErrorFromJson(r["error"]);
        for (std::size_t i : pending) out[i] = std::unexpected(e);
        return out;
      }
      // Neither "ok": true nor an error (a line the program forged, say): the worker's output
      // can no longer be trusted, so it is replaced like for a malformed payload.
      failure = worker_->Breach("malformed ground response (neither ok nor an error)");
    }
    if (!failure) {
      auto decoded = DecodeGroundResponse(response->payload, pending.size());
      if (!decoded) {
        failure = worker_->Breach("malformed ground response (" + decoded.error() + ")");
      } else {
        for (std::size_t k = 0; k < pending.size(); ++k) out[pending[k]] = std::move((*decoded)[k]);
        const Json& busy =
            response->header.contains("busy_ns") ? response->header["busy_ns"] : Json();
        RecordCost(pending.size(), started, sent, received, Clock::now(),
                   busy.is_number_unsigned() ? busy.get<std::uint64_t>() : 0);
        pending.clear();
        break;
      }
    }
    const WorkerFailure& f = *failure;
    auto stuck = pending.begin();
    if (f.item) {
      stuck = std::find(pending.begin(), pending.end(), static_cast<std::size_t>(*f.item));
      if (stuck == pending.end()) stuck = pending.begin();
    }
    out[*stuck] = std::unexpected(FromWorkerFailure(f, limits_, /*loading=*/false));
    pending.erase(stuck);
    ++replacements_;
    ++replaced;
  }
  for (std::size_t i : pending) {
    out[i] = std::unexpected(MakeProgramError(
        ProgramErrorKind::kTimeout,
        fmt::format("not run: the worker was replaced {} times in this batch", replaced)));
  }
  return out;
}

void PythonProgram::RecordCost(std::size_t calls, Clock::time_point started, Clock::time_point sent,
                               Clock::time_point received, Clock::time_point decoded,
                               std::uint64_t busy_ns) {
  using Seconds = std::chrono::duration<double>;
  const double busy = static_cast<double>(busy_ns) * 1e-9;
  const double trip = Seconds(received - sent).count();
  // The worker's time in the calls scales with the batch; so does encoding and decoding. The
  // rest of the exchange (system calls, waking the two processes) is the fixed cost.
  const double per_call =
      (busy + Seconds(sent - started).count() + Seconds(decoded - received).count()) /
      static_cast<double>(calls);
  const double fixed = std::max(0.0, trip - busy);
  constexpr double kWeight = 0.2;  // of the newest batch in the running estimate
  if (!cost_) {
    cost_ = GroundingCost{fixed, per_call};
  } else {
    cost_->round_trip_seconds += kWeight * (fixed - cost_->round_trip_seconds);
    cost_->per_call_seconds += kWeight * (per_call - cost_->per_call_seconds);
  }
}

std::optional<GroundingCost> PythonProgram::cost() const {
  std::lock_guard lock(mutex_);
  return cost_;
}

Result<Plan> PythonProgram::Ground(const ParameterVector& params, std::uint64_t call_seed) {
  auto r = GroundDetailed(params, call_seed);
  if (!r) return std::unexpected(r.error().ToError());
  return std::move(*r);
}

std::vector<Result<Plan>> PythonProgram::GroundBatch(const std::vector<ParameterVector>& params,
                                                     const std::vector<std::uint64_t>& seeds) {
  auto detailed = GroundBatchDetailed(params, seeds);
  std::vector<Result<Plan>> out;
  out.reserve(detailed.size());
  for (auto& r : detailed) {
    if (r) {
      out.emplace_back(std::move(*r));
    } else {
      out.emplace_back(std::unexpected(r.error().ToError()));
    }
  }
  return out;
}

}  // namespace ifl::program
