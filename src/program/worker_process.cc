#include "program/worker_process.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <thread>
#include <utility>
#include <vector>

#include "program/process_memory.h"

#ifndef IFL_WORKER_BUILD_PATH
#define IFL_WORKER_BUILD_PATH ""
#endif

namespace ifl::program {

namespace {

constexpr const char* kWorkerName = "instructflow-worker";

}  // namespace

Result<std::filesystem::path> FindWorkerExecutable() {
  if (const char* env = std::getenv("IFL_WORKER"); env != nullptr && *env != '\0') {
    if (access(env, X_OK) == 0) return std::filesystem::path(env);
    return MakeError(ErrorCode::kNotFound, fmt::format("IFL_WORKER={} is not executable", env));
  }
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto beside = self.parent_path() / kWorkerName;
    if (access(beside.c_str(), X_OK) == 0) return beside;
  }
  const std::filesystem::path built(IFL_WORKER_BUILD_PATH);
  if (!built.empty() && access(built.c_str(), X_OK) == 0) return built;
  return MakeError(
      ErrorCode::kNotFound,
      fmt::format("{} not found (set IFL_WORKER, or install it next to the binary)", kWorkerName));
}

WorkerProcess::WorkerProcess(std::filesystem::path executable, SandboxLimits limits,
                             std::shared_ptr<WorkerZygote> zygote)
    : executable_(std::move(executable)), limits_(limits), zygote_(std::move(zygote)) {}

WorkerProcess::~WorkerProcess() {
  Kill();
  if (progress_ != nullptr) munmap(progress_, sizeof(WorkerProgress));
}

Status WorkerProcess::Spawn() {
  Kill();
  ready_ = false;
  buffer_.clear();
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    return MakeError(ErrorCode::kUnavailable, ErrnoMessage("socketpair"));
  }
  const int memfd = memfd_create("ifl-worker-progress", MFD_CLOEXEC);
  if (memfd < 0 || ftruncate(memfd, sizeof(WorkerProgress)) != 0) {
    close(sv[0]);
    close(sv[1]);
    if (memfd >= 0) close(memfd);
    return MakeError(ErrorCode::kUnavailable, ErrnoMessage("memfd_create"));
  }
  if (progress_ != nullptr) munmap(progress_, sizeof(WorkerProgress));
  void* page = mmap(nullptr, sizeof(WorkerProgress), PROT_READ | PROT_WRITE, MAP_SHARED, memfd, 0);
  progress_ = page == MAP_FAILED ? nullptr : new (page) WorkerProgress();

  spawned_at_ = std::chrono::steady_clock::now();
  from_zygote_ = false;
  if (zygote_ != nullptr) {
    if (auto pid = zygote_->Fork(sv[1], memfd, limits_)) {
      close(sv[1]);
      close(memfd);
      fd_ = sv[0];
      pid_ = *pid;
      from_zygote_ = true;
      return {};
    }
    // The zygote could not be started or restarted: fall back to fork + exec.
  }
  return SpawnExec(sv, memfd);
}

Status WorkerProcess::SpawnExec(int sv[2], int memfd) {
  // Everything the child needs is prepared before fork (the host may be multi-threaded).
  const std::string exe = executable_.string();
  std::vector<std::string> args = {exe,
                                   "--as-mb",
                                   std::to_string(limits_.address_space_bytes >> 20),
                                   "--cpu-seconds",
                                   std::to_string(limits_.cpu_seconds),
                                   "--open-files",
                                   std::to_string(limits_.open_files),
                                   "--output-bytes",
                                   std::to_string(limits_.output_bytes)};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  char* envp[] = {nullptr};
  const pid_t parent = getpid();
  const int devnull = open("/dev/null", O_RDWR | O_CLOEXEC);

  const pid_t pid = fork();
  if (pid < 0) {
    close(sv[0]);
    close(sv[1]);
    close(memfd);
    if (devnull >= 0) close(devnull);
    return MakeError(ErrorCode::kUnavailable, ErrnoMessage("fork"));
  }
  if (pid == 0) {
    // Child: only async-signal-safe calls until execve.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    // Move the descriptors out of the way first, then into place.
    const int s = fcntl(sv[1], F_DUPFD, 10);
    const int m = fcntl(memfd, F_DUPFD, 10);
    const int n = fcntl(devnull, F_DUPFD, 10);
    if (s < 0 || m < 0 || n < 0) _exit(127);
    if (dup2(s, 0) < 0 || dup2(n, 1) < 0 || dup2(n, 2) < 0 || dup2(s, kWorkerResponseFd) < 0 ||
        dup2(m, kWorkerProgressFd) < 0) {
      _exit(127);
    }
    close_range(kWorkerProgressFd + 1, ~0u, 0);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    execve(exe.c_str(), argv.data(), envp);
    _exit(127);
  }
  close(sv[1]);
  close(memfd);
  if (devnull >= 0) close(devnull);
  fd_ = sv[0];
  pid_ = pid;
  return {};
}

Status WorkerProcess::WaitReady() {
  if (ready_) return {};
  // The deadline counts from now, when the host starts waiting: a spare worker may have been
  // spawned long ago (before a model answer that took minutes) and be ready since. A worker
  // that died while idle, or did not start in time, is replaced, with a short backoff.
  std::string last;
  ErrorCode code = ErrorCode::kUnavailable;
  for (int attempt = 0; attempt < kStartAttempts; ++attempt) {
    if (attempt > 0) {
      std::this_thread::sleep_for(kStartBackoff * (1 << (attempt - 1)));
      Kill();
    }
    if (!alive()) {
      if (Status s = Spawn(); !s) {
        last = s.error().message;
        continue;
      }
    }
    ++start_attempts_;
    const auto waiting_since = std::chrono::steady_clock::now();
    auto line = Read(waiting_since + limits_.start_timeout, /*per_item=*/false);
    if (!line) {
      code = line.error().what == WorkerFailure::What::kTimeout ? ErrorCode::kTimeout
                                                                : ErrorCode::kUnavailable;
      last = line.error().message;
      continue;
    }
    Json j = Json::parse(*line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.value("ready", false)) {
      // The worker itself refused to start (e.g. the sandbox could not be set up): trying
      // again would fail the same way.
      const std::string why = j.is_object() ? j.value("error", *line) : *line;
      Kill();
      return MakeError(ErrorCode::kUnavailable, "worker did not start: " + why);
    }
    // A ready line sent long ago by a worker that has died since (a spare killed while idle).
    if (int status = 0; waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      Kill();
      last = "the worker died while idle";
      continue;
    }
    ready_ = true;
    start_time_ = std::chrono::duration_cast<std::chrono::microseconds>(
        std::chrono::steady_clock::now() - spawned_at_);
    return {};
  }
  return MakeError(code, fmt::format("worker did not start after {} attempts: {}", kStartAttempts,
                                     last.empty() ? "no ready line" : last));
}

std::expected<Json, WorkerFailure> WorkerProcess::Request(Json request,
                                                          std::chrono::milliseconds timeout) {
  auto reply = Request(std::move(request), {}, timeout);
  if (!reply) return std::unexpected(std::move(reply.error()));
  return std::move(reply->header);
}

std::expected<WorkerReply, WorkerFailure> WorkerProcess::Request(
    Json request, std::string_view payload, std::chrono::milliseconds timeout) {
  if (!ready_) {
    if (Status s = WaitReady(); !s) {
      return std::unexpected(WorkerFailure{WorkerFailure::What::kDied, s.error().message, {}});
    }
  }
  const std::uint64_t id = next_id_++;
  request["id"] = id;
  if (!payload.empty()) request["bytes"] = payload.size();
  const bool per_item = request.value("op", "") == "ground";
  std::string line = request.dump(-1, ' ', false, Json::error_handler_t::replace);
  line += '\n';
  // The line and the payload in one system call.
  std::string_view parts[2] = {line, payload};
  while (!parts[0].empty() || !parts[1].empty()) {
    iovec iov[2] = {{const_cast<char*>(parts[0].data()), parts[0].size()},
                    {const_cast<char*>(parts[1].data()), parts[1].size()}};
    msghdr msg{};
    msg.msg_iov = iov;
    msg.msg_iovlen = 2;
    const ssize_t n = sendmsg(fd_, &msg, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      return std::unexpected(Reap(WorkerFailure::What::kDied, ErrnoMessage("send"), false));
    auto sent = static_cast<std::size_t>(n);
    for (std::string_view& part : parts) {
      const std::size_t k = std::min(sent, part.size());
      part.remove_prefix(k);
      sent -= k;
    }
  }
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  auto reply = Read(deadline, per_item);
  if (!reply) return std::unexpected(reply.error());
  WorkerReply out{Json::parse(*reply, nullptr, false), {}};
  const Json& j = out.header;
  if (j.is_discarded() || !j.is_object() || !j.contains("id") || !j["id"].is_number_unsigned() ||
      j["id"].get<std::uint64_t>() != id) {
    return std::unexpected(
        Reap(WorkerFailure::What::kProtocol, "the worker sent a malformed response", per_item));
  }
  if (j.contains("bytes")) {
    if (!j["bytes"].is_number_unsigned() || j["bytes"].get<std::uint64_t>() > kMaxResponseBytes) {
      return std::unexpected(
          Reap(WorkerFailure::What::kProtocol, "the worker's response is too large", per_item));
    }
    // The payload follows the line at once: no program code runs in between.
    auto bytes = Read(std::chrono::steady_clock::now() + limits_.call_timeout, false,
                      j["bytes"].get<std::size_t>());
    if (!bytes) return std::unexpected(bytes.error());
    out.payload = std::move(*bytes);
  }
  return out;
}

WorkerFailure WorkerProcess::Breach(std::string message) {
  return Reap(WorkerFailure::What::kProtocol, std::move(message), true);
}

std::expected<std::string, WorkerFailure> WorkerProcess::Read(
    std::chrono::steady_clock::time_point hard_deadline, bool per_item,
    std::optional<std::size_t> size) {
  using ReadClock = std::chrono::steady_clock;
  std::uint64_t ticks = progress_ != nullptr ? progress_->ticks.load() : 0;
  auto item_started = ReadClock::now();
  for (;;) {
    if (size) {
      if (buffer_.size() == *size) return std::exchange(buffer_, {});
      if (buffer_.size() > *size) {
        std::string bytes = buffer_.substr(0, *size);
        buffer_.erase(0, *size);
        return bytes;
      }
    } else if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
      std::string line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      return line;
    }
    const auto now = ReadClock::now();
    ReadClock::time_point deadline = hard_deadline;
    if (per_item) {
      const std::uint64_t t = progress_ != nullptr ? progress_->ticks.load() : ticks;
      if (t != ticks) {
        ticks = t;
        item_started = now;
      }
      deadline = item_started + limits_.call_timeout;
    }
    // Past the deadline, whatever the worker has already sent is still read (one poll that
    // does not wait) before it counts as timed out.
    const bool expired = now >= deadline;
    auto wait = expired ? std::chrono::milliseconds(0)
                        : std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now) +
                              std::chrono::milliseconds(1);
    if (per_item) wait = std::min(wait, std::chrono::milliseconds(20));
    pollfd p{fd_, POLLIN, 0};
    const int rc = poll(&p, 1, static_cast<int>(wait.count()));
    if (rc < 0) {
      if (errno == EINTR) continue;
      return std::unexpected(Reap(WorkerFailure::What::kDied, ErrnoMessage("poll"), per_item));
    }
    if (rc == 0) {
      if (expired) {
        return std::unexpected(Reap(WorkerFailure::What::kTimeout, "timed out", per_item));
      }
      continue;
    }
    char chunk[1 << 16];
    const ssize_t n = read(fd_, chunk, sizeof chunk);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) return std::unexpected(Reap(WorkerFailure::What::kDied, "", per_item));
    buffer_.append(chunk, static_cast<std::size_t>(n));
    if (buffer_.size() > kMaxResponseBytes) {
      return std::unexpected(
          Reap(WorkerFailure::What::kProtocol, "the worker's response is too large", per_item));
    }
  }
}

WorkerFailure WorkerProcess::Reap(WorkerFailure::What what, std::string message, bool read_item) {
  WorkerFailure f{what, std::move(message), {}};
  if (read_item && progress_ != nullptr) f.item = progress_->item.load();
  if (pid_ > 0) {
    int status = 0;
    pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == 0) {
      kill(pid_, SIGKILL);
      r = waitpid(pid_, &status, 0);
    } else if (what == WorkerFailure::What::kTimeout) {
      r = 0;  // it had died already; report the timeout anyway
    }
    if (r == pid_ && what != WorkerFailure::What::kTimeout) {
      std::string how;
      if (WIFSIGNALED(status)) {
        how =
            fmt::format("killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
      } else if (WIFEXITED(status)) {
        how = fmt::format("exited with status {}", WEXITSTATUS(status));
      }
      f.message = f.message.empty() ? "the worker " + how : f.message + "; the worker " + how;
    }
    pid_ = -1;
  }
  if (fd_ >= 0) {
    close(fd_);
    fd_ = -1;
  }
  ready_ = false;
  buffer_.clear();
  return f;
}

void WorkerProcess::Kill() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  if (fd_ >= 0) {
    close(fd_);
    fd_ = -1;
  }
  ready_ = false;
  buffer_.clear();
}

std::uint64_t WorkerProcess::ResidentBytes() const { return ResidentBytesOf(pid_); }

}  // namespace ifl::program
