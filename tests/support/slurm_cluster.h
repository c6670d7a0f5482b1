// Test fixture: a private single-node Slurm cluster (munged, slurmctld, slurmd from Debian's
// munge and slurm-wlm) started from a configuration generated in a temporary folder, with its
// own munge key and socket, non-default ports, no accounting, no cgroups; SLURM_CONF points at
// it for this process and its children. Stop() ends exactly the daemons Start() started (by
// their PIDs; they run in the foreground, -F / -D). Known to work as root with Slurm 22.05.
#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace ifl::testing_support {

class SlurmCluster {
 public:
  SlurmCluster() = default;
  SlurmCluster(const SlurmCluster&) = delete;
  SlurmCluster& operator=(const SlurmCluster&) = delete;
  ~SlurmCluster() { Stop(); }

  // The path of `name` in PATH, /usr/sbin or /sbin, or "" when absent.
  static std::string Which(const std::string& name) {
    std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
    path += ":/usr/sbin:/sbin:/usr/bin";
    std::stringstream dirs(path);
    for (std::string dir; std::getline(dirs, dir, ':');) {
      if (dir.empty()) continue;
      const auto candidate = std::filesystem::path(dir) / name;
      if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
    return "";
  }

  // Why the cluster cannot run here ("" when it can): the packages are absent, or not root.
  static std::string Unavailable() {
    std::string missing;
    for (const char* p :
         {"munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scancel"}) {
      if (Which(p).empty()) missing += std::string(missing.empty() ? "" : ", ") + p;
    }
    if (!missing.empty()) {
      return "Slurm is not installed (missing " + missing +
             "): scripts/setup.sh installs Debian's slurm-wlm and munge";
    }
    if (::geteuid() != 0)
      return "the private Slurm cluster runs its daemons as root (SlurmUser=root)";
    return "";
  }

  // Starts the daemons in `dir` (created) and waits until the node is idle. "" on success,
  // else what failed (the daemons started so far are stopped).
  std::string Start(const std::filesystem::path& dir) {
    namespace fs = std::filesystem;
    dir_ = dir;
    fs::remove_all(dir);
    for (const char* sub : {"munge", "state", "spool", "log"}) fs::create_directories(dir / sub);
    // munged refuses a socket folder that is not searchable by all.
    fs::permissions(dir, fs::perms(0755));
    fs::permissions(dir / "munge", fs::perms(0755));
    const fs::path key = dir / "munge" / "munge.key";
    {
      std::ifstream random("/dev/urandom", std::ios::binary);
      std::string bytes(1024, '\0');
      random.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      std::ofstream(key, std::ios::binary) << bytes;
    }
    fs::permissions(key, fs::perms(0600));
    const fs::path socket = dir / "munge" / "munge.socket";
    if (!Spawn(
            {Which("munged"), "--foreground", "--socket=" + socket.string(),
             "--key-file=" + key.string(), "--pid-file=" + (dir / "munge" / "munged.pid").string(),
             "--seed-file=" + (dir / "munge" / "munged.seed").string(),
             "--log-file=" + (dir / "log" / "munged.log").string()},
            dir / "log" / "munged.out")) {
      return Fail("cannot start munged");
    }
    if (!WaitFor([&] { return fs::exists(socket); }, 10)) return Fail("munged made no socket");

    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    std::string node(host);
    node = node.substr(0, node.find('.'));
    const int ctld_port = FreePort(), slurmd_port = FreePort();
    const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
    const fs::path conf = dir / "slurm.conf";
    std::ofstream(conf) << "ClusterName=ifltest\n"
                        << "SlurmctldHost=" << node << "(127.0.0.1)\n"
                        << "SlurmUser=root\nSlurmdUser=root\n"
                        << "SlurmctldPort=" << ctld_port << "\nSlurmdPort=" << slurmd_port << "\n"
                        << "AuthType=auth/munge\nCredType=cred/munge\n"
                        << "AuthInfo=socket=" << socket.string() << "\n"
                        << "StateSaveLocation=" << (dir / "state").string() << "\n"
                        << "SlurmdSpoolDir=" << (dir / "spool").string() << "\n"
                        << "SlurmctldPidFile=" << (dir / "slurmctld.pid").string() << "\n"
                        << "SlurmdPidFile=" << (dir / "slurmd.pid").string() << "\n"
                        << "SlurmctldLogFile=" << (dir / "log" / "slurmctld.log").string() << "\n"
                        << "SlurmdLogFile=" << (dir / "log" / "slurmd.log").string() << "\n"
                        << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
                        << "JobAcctGatherType=jobacct_gather/none\n"
                        << "AccountingStorageType=accounting_storage/none\n"
                        << "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core\n"
                        << "SchedulerType=sched/backfill\nMpiDefault=none\nReturnToService=2\n"
                        << "NodeName=" << node << " NodeAddr=127.0.0.1 CPUs=" << cpus
                        << " State=UNKNOWN\n"
                        << "PartitionName=debug Nodes=" << node
                        << " Default=YES MaxTime=INFINITE State=UP\n";
    ::setenv("SLURM_CONF", conf.c_str(), 1);
    if (!Spawn({Which("slurmctld"), "-D", "-i", "-f", conf.string()},
               dir / "log" / "slurmctld.out")) {
      return Fail("cannot start slurmctld");
    }
    if (!Spawn({Which("slurmd"), "-D", "-f", conf.string(), "-N", node},
               dir / "log" / "slurmd.out")) {
      return Fail("cannot start slurmd");
    }
    if (!WaitFor([] { return Output("sinfo --noheader --format=%T").find("idle") == 0; }, 30)) {
      return Fail("the node did not become idle");
    }
    return "";
  }

  // Cancels what is left in the queue, then stops the daemons started, newest first.
  void Stop() {
    if (pids_.empty()) return;
    Output("scancel --user=root");
    for (auto it = pids_.rbegin(); it != pids_.rend(); ++it) {
      ::kill(*it, SIGTERM);
      int status = 0;
      bool ended = WaitFor([&] { return ::waitpid(*it, &status, WNOHANG) == *it; }, 10);
      if (!ended) {
        ::kill(*it, SIGKILL);
        ::waitpid(*it, &status, 0);
      }
    }
    pids_.clear();
  }

  // The stdout of a shell command (run with this process's SLURM_CONF).
  static std::string Output(const std::string& command) {
    std::string text;
    if (FILE* pipe = ::popen((command + " 2>/dev/null").c_str(), "r")) {
      char buffer[4096];
      for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
        text.append(buffer, n);
      ::pclose(pipe);
    }
    return text;
  }

  // Polls `done` every 100 ms for up to `seconds`.
  template <typename F>
  static bool WaitFor(F done, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!done()) {
      if (std::chrono::steady_clock::now() > deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return true;
  }

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::string Fail(const std::string& what) {
    Stop();
    return what + " (logs in " + (dir_ / "log").string() + ")";
  }

  bool Spawn(const std::vector<std::string>& argv, const std::filesystem::path& log) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = 0;
    const int rc = ::posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) return false;
    pids_.push_back(pid);
    return true;
  }

  // A TCP port nothing listens on now (the kernel's choice for port 0).
  static int FreePort() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = 0;
    socklen_t length = sizeof address;
    ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
    const int port = ntohs(address.sin_port);
    ::close(fd);
    return port;
  }

  std::filesystem::path dir_;
  std::vector<pid_t> pids_;
};

}  // namespace ifl::testing_support
