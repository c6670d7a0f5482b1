#include "program/worker_zygote.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "core/json.h"
#include "program/process_memory.h"
#include "program/worker/progress.h"

namespace ifl::program {

namespace {

// One packet from `fd` within `timeout`; empty with `error` set on timeout, EOF or failure.
std::string ReceivePacket(int fd, std::chrono::milliseconds timeout, std::string* error) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      *error = "timed out";
      return {};
    }
    pollfd p{fd, POLLIN, 0};
    const int rc = poll(&p, 1, static_cast<int>(left.count()) + 1);
    if (rc < 0 && errno == EINTR) continue;
    if (rc < 0) {
      *error = ErrnoMessage("poll");
      return {};
    }
    if (rc == 0) continue;
    char buf[4096];
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      *error = n == 0 ? "the zygote closed its socket" : ErrnoMessage("recv");
      return {};
    }
    return std::string(buf, static_cast<std::size_t>(n));
  }
}

}  // namespace

WorkerZygote::WorkerZygote(std::filesystem::path executable,
                           std::chrono::milliseconds start_timeout)
    : executable_(std::move(executable)), start_timeout_(start_timeout) {}

WorkerZygote::~WorkerZygote() { Kill(); }

pid_t WorkerZygote::pid() const {
  std::lock_guard lock(mutex_);
  return pid_;
}

int WorkerZygote::restarts() const {
  std::lock_guard lock(mutex_);
  return restarts_;
}

Status WorkerZygote::Start() {
  std::lock_guard lock(mutex_);
  if (pid_ > 0) return {};
  return StartLocked();
}

void WorkerZygote::Kill() {
  std::lock_guard lock(mutex_);
  KillLocked();
}

void WorkerZygote::KillLocked() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  if (control_ >= 0) {
    close(control_);
    control_ = -1;
  }
}

Status WorkerZygote::StartLocked() {
  KillLocked();
  // Workers are forked by the zygote's short-lived intermediate child; as a subreaper this
  // process adopts them, so it can reap them and their PR_SET_PDEATHSIG follows the host.
  if (prctl(PR_SET_CHILD_SUBREAPER, 1) != 0) {
    return MakeError(ErrorCode::kUnavailable, ErrnoMessage("prctl(PR_SET_CHILD_SUBREAPER)"));
  }
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, sv) != 0) {
    return MakeError(ErrorCode::kUnavailable, ErrnoMessage("socketpair"));
  }
  const std::string exe = executable_.string();
  std::string flag = "--zygote";
  char* argv[] = {const_cast<char*>(exe.c_str()), flag.data(), nullptr};
  char* envp[] = {nullptr};
  const pid_t parent = getpid();
  const int devnull = open("/dev/null", O_RDWR | O_CLOEXEC);
  const pid_t pid = fork();
  if (pid < 0) {
    close(sv[0]);
    close(sv[1]);
    if (devnull >= 0) close(devnull);
    return MakeError(ErrorCode::kUnavailable, ErrnoMessage("fork"));
  }
  if (pid == 0) {
    // Child: only async-signal-safe calls until execve.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    const int s = fcntl(sv[1], F_DUPFD, 10);
    const int n = fcntl(devnull, F_DUPFD, 10);
    if (s < 0 || n < 0) _exit(127);
    if (dup2(n, 0) < 0 || dup2(n, 1) < 0 || dup2(n, 2) < 0 || dup2(s, kWorkerResponseFd) < 0) {
      _exit(127);
    }
    close_range(kWorkerResponseFd + 1, ~0u, 0);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    execve(exe.c_str(), argv, envp);
    _exit(127);
  }
  close(sv[1]);
  if (devnull >= 0) close(devnull);
  pid_ = pid;
  control_ = sv[0];
  if (started_once_) ++restarts_;
  started_once_ = true;
  std::string error;
  const std::string line = ReceivePacket(control_, start_timeout_, &error);
  const Json j = Json::parse(line, nullptr, false);
  if (line.empty() || j.is_discarded() || !j.is_object() || !j.value("ready", false)) {
    const std::string why = line.empty() ? error : (j.is_object() ? j.value("error", line) : line);
    KillLocked();
    return MakeError(ErrorCode::kUnavailable, "the worker zygote did not start: " + why);
  }
  return {};
}

Result<pid_t> WorkerZygote::Fork(int worker_socket, int progress_memfd,
                                 const SandboxLimits& limits) {
  std::lock_guard lock(mutex_);
  // A zygote that died (or was killed) since the last request is replaced once.
  for (int attempt = 0;; ++attempt) {
    if (pid_ <= 0) IFL_TRY(StartLocked());
    auto pid = ForkLocked(worker_socket, progress_memfd, limits);
    if (pid || attempt > 0) return pid;
    KillLocked();
  }
}

Result<pid_t> WorkerZygote::ForkLocked(int worker_socket, int progress_memfd,
                                       const SandboxLimits& limits) {
  const std::string request = Json{
      {"as_mb", limits.address_space_bytes >> 20},
      {"cpu_seconds", limits.cpu_seconds},
      {"open_files", limits.open_files},
      {"output_bytes",
       limits.output_bytes}}.dump();
  const int fds[2] = {worker_socket, progress_memfd};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof fds)] = {};
  iovec iov{const_cast<char*>(request.data()), request.size()};
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  cmsghdr* c = CMSG_FIRSTHDR(&msg);
  c->cmsg_level = SOL_SOCKET;
  c->cmsg_type = SCM_RIGHTS;
  c->cmsg_len = CMSG_LEN(sizeof fds);
  std::memcpy(CMSG_DATA(c), fds, sizeof fds);
  ssize_t sent;
  while ((sent = sendmsg(control_, &msg, MSG_NOSIGNAL)) < 0 && errno == EINTR) {
  }
  if (sent != static_cast<ssize_t>(request.size())) {
    return MakeError(ErrorCode::kUnavailable, ErrnoMessage("sending to the worker zygote"));
  }
  std::string error;
  const std::string reply = ReceivePacket(control_, start_timeout_, &error);
  const Json j = Json::parse(reply, nullptr, false);
  if (reply.empty() || j.is_discarded() || !j.is_object()) {
    return MakeError(ErrorCode::kUnavailable,
                     "the worker zygote did not answer: " + (reply.empty() ? error : reply));
  }
  if (!j.contains("pid") || !j["pid"].is_number_integer() || j["pid"].get<long long>() <= 0) {
    return MakeError(ErrorCode::kUnavailable,
                     "the worker zygote could not fork: " + j.value("error", reply));
  }
  return static_cast<pid_t>(j["pid"].get<long long>());
}

std::uint64_t WorkerZygote::ResidentBytes() const { return ResidentBytesOf(pid()); }

}  // namespace ifl::program
