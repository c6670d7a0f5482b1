#include "llm/command_provider.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

extern char** environ;

namespace ifl::llm {
namespace {

// Blocks SIGPIPE in this thread while a child's stdin is written (a child that exits early
// must not kill us) and discards a pending one afterwards.
class SigpipeGuard {
 public:
  SigpipeGuard() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeGuard() {
    sigset_t pending;
    sigpending(&pending);
    if (sigismember(&pending, SIGPIPE)) {
      const timespec zero{0, 0};
      sigtimedwait(&pipe_, nullptr, &zero);
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }

 private:
  sigset_t pipe_, old_;
};

struct Pipe {
  int fd[2] = {-1, -1};
  ~Pipe() {
    for (int f : fd) {
      if (f >= 0) ::close(f);
    }
  }
  void Close(int end) {
    if (fd[end] >= 0) ::close(fd[end]);
    fd[end] = -1;
  }
};

}  // namespace

Result<ChatResponse> CommandProvider::Chat(const std::vector<Message>& messages,
                                           const ChatOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Json request = RequestToJson(options_.model, messages, options);
  if (!options.role.empty()) request["role"] = options.role;
  if (!options.episode.empty()) request["episode"] = options.episode;
  const std::string input = request.dump() + "\n";

  Pipe in, out, err;
  if (::pipe2(in.fd, O_CLOEXEC) != 0 || ::pipe2(out.fd, O_CLOEXEC) != 0 ||
      ::pipe2(err.fd, O_CLOEXEC) != 0) {
    return MakeError(ErrorCode::kIo, fmt::format("pipe: {}", std::strerror(errno)));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in.fd[0], 0);
  posix_spawn_file_actions_adddup2(&actions, out.fd[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err.fd[1], 2);
  const char* argv[] = {"/bin/sh", "-c", command_.c_str(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, "/bin/sh", &actions, nullptr, const_cast<char**>(argv), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    return MakeError(ErrorCode::kUnavailable,
                     fmt::format("cannot start '{}': {}", command_, std::strerror(rc)));
  }
  in.Close(0), out.Close(1), err.Close(1);
  ::fcntl(in.fd[1], F_SETFL, O_NONBLOCK);

  SigpipeGuard sigpipe_guard;
  std::string stdout_text, stderr_text;
  std::size_t written = 0;
  bool timed_out = false;
  const auto deadline = start + options_.timeout;
  while (out.fd[0] >= 0 || err.fd[0] >= 0) {
    pollfd fds[3];
    int n = 0;
    if (in.fd[1] >= 0) fds[n++] = {in.fd[1], POLLOUT, 0};
    if (out.fd[0] >= 0) fds[n++] = {out.fd[0], POLLIN, 0};
    if (err.fd[0] >= 0) fds[n++] = {err.fd[0], POLLIN, 0};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    if (::poll(fds, n, static_cast<int>(std::min<long long>(left.count(), 1000))) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < n; ++i) {
      if (fds[i].revents == 0) continue;
      if (fds[i].fd == in.fd[1]) {
        const ssize_t w = ::write(in.fd[1], input.data() + written, input.size() - written);
        if (w > 0) written += static_cast<std::size_t>(w);
        if (w < 0 && errno != EAGAIN && errno != EINTR) written = input.size();  // EPIPE
        if (written == input.size()) in.Close(1);
      } else {
        char buffer[65536];
        const ssize_t r = ::read(fds[i].fd, buffer, sizeof buffer);
        if (r > 0) {
          (fds[i].fd == out.fd[0] ? stdout_text : stderr_text).append(buffer, r);
        } else if (r == 0 || (errno != EAGAIN && errno != EINTR)) {
          (fds[i].fd == out.fd[0] ? out : err).Close(0);
        }
      }
    }
  }
  if (timed_out) {
    ::kill(-pid, SIGKILL);
    ::kill(pid, SIGKILL);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  auto tail = [&] {
    return stderr_text.size() > 500 ? "..." + stderr_text.substr(stderr_text.size() - 500)
                                    : stderr_text;
  };
  if (timed_out) {
    return MakeError(ErrorCode::kTimeout,
                     fmt::format("'{}' gave no answer within {} ms; stderr: {}", command_,
                                 options_.timeout.count(), tail()));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return MakeError(
        ErrorCode::kUnavailable,
        fmt::format("'{}' failed ({} {}); stderr: {}", command_,
                    WIFEXITED(status) ? "exit status" : "signal",
                    WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status), tail()));
  }
  ChatResponse response;
  response.text = std::move(stdout_text);
  response.model = options_.model;
  response.finish_reason = "stop";
  response.latency_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return response;
}

}  // namespace ifl::llm
