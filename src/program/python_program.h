// The sandboxed Python runtime of model-written plan programs. ProgramRuntime::Load extracts
// the code from a model's reply, runs it in a fresh locked-down worker process with a domain's
// API (domains/program_api.h), validates gen_plan/gen_domain and returns a PythonProgram: a
// Grounder whose calls run in that worker under wall-clock limits. A worker that hangs, crashes
// or breaks the protocol is killed and replaced (the program is loaded again) transparently.
#pragma once

#include <chrono>
#include <cstdint>
#include <expected>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "domains/program_api.h"
#include "program/code_extraction.h"
#include "program/grounder.h"
#include "program/program_error.h"
#include "program/sandbox_limits.h"
#include "program/worker_process.h"

namespace ifl::program {

template <typename T>
using ProgramResult = std::expected<T, ProgramError>;

class PythonProgram final : public Grounder {
 public:
  ~PythonProgram() override;

  const ParameterDomain& domain() const override { return domain_; }
  // Results carry ProgramError::ToError(); KindOf(error) recovers the kind.
  Result<Plan> Ground(const ParameterVector& params, std::uint64_t call_seed) override;
  std::vector<Result<Plan>> GroundBatch(const std::vector<ParameterVector>& params,
                                        const std::vector<std::uint64_t>& seeds) override;
  // Running estimates over this program's batches (nullopt before the first one).
  std::optional<GroundingCost> cost() const override;

  // The same with the structured error. A failing call never affects the other calls of a
  // batch; a hanging or crashing one is reported as such and the batch goes on in a new worker
  // (after `max_replacements_per_batch` replacements the remaining calls fail as timeouts).
  ProgramResult<Plan> GroundDetailed(const ParameterVector& params, std::uint64_t call_seed);
  std::vector<ProgramResult<Plan>> GroundBatchDetailed(const std::vector<ParameterVector>& params,
                                                       const std::vector<std::uint64_t>& seeds);

  const std::string& code() const { return code_; }
  // What the program printed while loading (module level and gen_domain), capped.
  const std::string& load_output() const { return load_output_; }
  // Remark from code extraction (e.g. an unlabelled fence was used), or empty.
  const std::string& note() const { return note_; }
  // How many times the worker was replaced after a timeout or crash.
  int replacements() const { return replacements_; }
  // Resident memory of the current worker, bytes.
  std::uint64_t WorkerResidentBytes() const { return worker_->ResidentBytes(); }
  pid_t WorkerPid() const { return worker_->pid(); }
  // Whether the current worker was forked by the zygote.
  bool WorkerFromZygote() const { return worker_->from_zygote(); }
  static constexpr int kMaxReplacementsPerBatch = 3;

 private:
  friend class ProgramRuntime;
  PythonProgram() = default;
  // Starts a new worker and loads the program into it.
  ProgramResult<void> Reload();
  void RecordCost(std::size_t calls, std::chrono::steady_clock::time_point started,
                  std::chrono::steady_clock::time_point sent,
                  std::chrono::steady_clock::time_point received,
                  std::chrono::steady_clock::time_point decoded, std::uint64_t busy_ns);

  std::filesystem::path executable_;
  SandboxLimits limits_;
  std::shared_ptr<WorkerZygote> zygote_;  // null: replacements are fork + exec
  domains::ProgramApi api_;
  std::string code_;
  std::string note_;
  std::string load_output_;
  ParameterDomain domain_;
  std::unique_ptr<WorkerProcess> worker_;
  int replacements_ = 0;
  std::optional<GroundingCost> cost_;
  mutable std::mutex mutex_;  // one call at a time per worker
};

// How workers are started. kZygote forks them from a prepared template process (a few ms;
// docs/program-runtime.md); kExec is a fresh fork + exec each time (~0.5 s, the fallback the
// zygote path also uses when the template cannot be started).
enum class WorkerStart { kZygote, kExec };

struct RuntimeOptions {
  SandboxLimits limits;
  std::filesystem::path worker;   // empty: FindWorkerExecutable()
  bool keep_spare_worker = true;  // start the next worker while the current one is used
  WorkerStart start = WorkerStart::kZygote;
};

class ProgramRuntime {
 public:
  explicit ProgramRuntime(RuntimeOptions options = {});
  ~ProgramRuntime();

  // Extracts the code from `reply` (code_extraction.h) and loads it.
  ProgramResult<std::unique_ptr<PythonProgram>> Load(std::string_view reply,
                                                     const domains::ProgramApi& api);
  // Loads already extracted code.
  ProgramResult<std::unique_ptr<PythonProgram>> LoadCode(std::string code,
                                                         const domains::ProgramApi& api,
                                                         std::string note = {});

  const SandboxLimits& limits() const { return options_.limits; }
  // The fork server (kZygote; null before the first Load or with kExec).
  std::shared_ptr<WorkerZygote> zygote() const;
  // The pid of the spare worker started for the next Load (-1: none), for diagnostics.
  pid_t spare_pid() const;

 private:
  ProgramResult<std::unique_ptr<WorkerProcess>> TakeWorker();

  RuntimeOptions options_;
  mutable std::mutex mutex_;
  std::shared_ptr<WorkerZygote> zygote_;
  std::unique_ptr<WorkerProcess> spare_;
};

}  // namespace ifl::program
