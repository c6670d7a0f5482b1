#include "program/worker/lockdown.h"

#include <fcntl.h>
#include <grp.h>
#include <sched.h>
#include <seccomp.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <initializer_list>

namespace ifl::program {

namespace {

std::string SetLimit(int resource, rlim_t soft, rlim_t hard, const char* name) {
  const rlimit limit{soft, hard};
  if (setrlimit(resource, &limit) != 0) {
    return std::string("setrlimit(") + name + "): " + std::strerror(errno);
  }
  return {};
}

class Filter {
 public:
  Filter() : ctx_(seccomp_init(SCMP_ACT_ALLOW)) {}
  ~Filter() {
    if (ctx_ != nullptr) seccomp_release(ctx_);
  }
  Filter(const Filter&) = delete;
  Filter& operator=(const Filter&) = delete;

  bool ok() const { return ctx_ != nullptr && error_.empty(); }
  const std::string& error() const { return error_; }

  // Refuses `syscall` outright with `err`.
  void Deny(const char* syscall, int err = EPERM) { Add(syscall, err, 0, nullptr); }
  // Refuses `syscall` when the comparison holds.
  void DenyIf(const char* syscall, scmp_arg_cmp cmp, int err = EPERM) {
    Add(syscall, err, 1, &cmp);
  }
  std::string Load() {
    if (!ok()) return error_.empty() ? "seccomp_init failed" : error_;
    const int rc = seccomp_load(ctx_);
    if (rc != 0) return std::string("seccomp_load: ") + std::strerror(-rc);
    return {};
  }

 private:
  void Add(const char* syscall, int err, unsigned n, const scmp_arg_cmp* cmp) {
    if (ctx_ == nullptr) return;
    const int nr = seccomp_syscall_resolve_name(syscall);
    if (nr == __NR_SCMP_ERROR) return;  // not on this architecture
    const int rc = n == 0 ? seccomp_rule_add(ctx_, SCMP_ACT_ERRNO(err), nr, 0)
                          : seccomp_rule_add_array(ctx_, SCMP_ACT_ERRNO(err), nr, n, cmp);
    if (rc != 0 && error_.empty()) {
      error_ = std::string("seccomp rule for ") + syscall + ": " + std::strerror(-rc);
    }
  }

  scmp_filter_ctx ctx_;
  std::string error_;
};

}  // namespace

std::string Lockdown(const LockdownOptions& options) {
  // A network namespace without interfaces, while we may still create one (root only).
  (void)unshare(CLONE_NEWNET);
  prctl(PR_SET_DUMPABLE, 0, 0, 0, 0);

  if (std::string e = SetLimit(RLIMIT_CORE, 0, 0, "CORE"); !e.empty()) return e;
  if (std::string e = SetLimit(RLIMIT_FSIZE, 0, 0, "FSIZE"); !e.empty()) return e;
  if (std::string e =
          SetLimit(RLIMIT_AS, options.address_space_bytes, options.address_space_bytes, "AS");
      !e.empty()) {
    return e;
  }
  if (std::string e = SetLimit(RLIMIT_CPU, static_cast<rlim_t>(options.cpu_seconds),
                               static_cast<rlim_t>(options.cpu_seconds + 1), "CPU");
      !e.empty()) {
    return e;
  }
  if (std::string e = SetLimit(RLIMIT_NOFILE, static_cast<rlim_t>(options.open_files),
                               static_cast<rlim_t>(options.open_files), "NOFILE");
      !e.empty()) {
    return e;
  }
  (void)SetLimit(RLIMIT_MEMLOCK, 0, 0, "MEMLOCK");
  (void)SetLimit(RLIMIT_MSGQUEUE, 0, 0, "MSGQUEUE");
  (void)SetLimit(RLIMIT_NPROC, 0, 0, "NPROC");

  if (chdir("/") != 0) return std::string("chdir: ") + std::strerror(errno);
  if (geteuid() == 0) {
    // nobody/nogroup: files readable by everyone stay readable, nothing else.
    constexpr gid_t kNogroup = 65534;
    constexpr uid_t kNobody = 65534;
    if (setgroups(0, nullptr) != 0 || setgid(kNogroup) != 0 || setuid(kNobody) != 0) {
      return std::string("dropping root: ") + std::strerror(errno);
    }
  }

  Filter f;
  // Network.
  for (const char* s : {"socket", "socketpair", "connect", "bind", "listen", "accept", "accept4",
                        "sendto", "sendmsg", "sendmmsg", "recvfrom", "recvmsg", "recvmmsg"}) {
    f.Deny(s);
  }
  // Programs, processes and threads. clone3 gets ENOSYS so that glibc falls back to clone.
  for (const char* s : {"execve", "execveat", "fork", "vfork", "clone", "ptrace",
                        "process_vm_readv", "process_vm_writev", "unshare", "setns", "seccomp"}) {
    f.Deny(s);
  }
  f.Deny("clone3", ENOSYS);
  // Signals only to itself.
  const auto self = static_cast<scmp_datum_t>(getpid());
  f.DenyIf("kill", SCMP_A0(SCMP_CMP_NE, self));
  f.DenyIf("tgkill", SCMP_A0(SCMP_CMP_NE, self));
  f.Deny("tkill");
  f.Deny("rt_sigqueueinfo");
  f.Deny("rt_tgsigqueueinfo");
  f.Deny("pidfd_open");
  f.Deny("pidfd_send_signal");
  // Writing: only the response pipe.
  const auto out = static_cast<scmp_datum_t>(options.response_fd);
  for (const char* s : {"write", "writev", "pwrite64", "pwritev", "pwritev2"}) {
    f.DenyIf(s, SCMP_A0(SCMP_CMP_NE, out));
  }
  for (const char* s : {"sendfile", "splice", "tee", "vmsplice", "copy_file_range"}) f.Deny(s);
  f.DenyIf("dup2", SCMP_A1(SCMP_CMP_EQ, out));
  f.DenyIf("dup3", SCMP_A1(SCMP_CMP_EQ, out));
  // Opening for writing or creating; openat2 gets ENOSYS (its flags sit behind a pointer).
  for (const int flag : {O_WRONLY, O_RDWR, O_CREAT, O_TRUNC, O_APPEND}) {
    const auto m = static_cast<scmp_datum_t>(flag);
    f.DenyIf("open", SCMP_A1(SCMP_CMP_MASKED_EQ, m, m));
    f.DenyIf("openat", SCMP_A2(SCMP_CMP_MASKED_EQ, m, m));
  }
  f.Deny("openat2", ENOSYS);
  f.Deny("creat");
  // The file system and the machine.
  for (const char* s : {"unlink",        "unlinkat",        "rename",          "renameat",
                        "renameat2",     "mkdir",           "mkdirat",         "rmdir",
                        "chmod",         "fchmod",          "fchmodat",        "chown",
                        "fchown",        "lchown",          "fchownat",        "link",
                        "linkat",        "symlink",         "symlinkat",       "mknod",
                        "mknodat",       "truncate",        "ftruncate",       "utime",
                        "utimes",        "utimensat",       "futimesat",       "setxattr",
                        "lsetxattr",     "fsetxattr",       "removexattr",     "lremovexattr",
                        "fremovexattr",  "mount",           "umount2",         "chroot",
                        "pivot_root",    "reboot",          "init_module",     "finit_module",
                        "delete_module", "kexec_load",      "kexec_file_load", "swapon",
                        "swapoff",       "sethostname",     "setdomainname",   "acct",
                        "bpf",           "perf_event_open", "userfaultfd",     "keyctl",
                        "add_key",       "request_key",     "io_uring_setup",  "memfd_create",
                        "setrlimit",     "setuid",          "setgid",          "setreuid",
                        "setregid",      "setresuid",       "setresgid",       "setgroups",
                        "personality",   "chdir",           "fchdir"}) {
    f.Deny(s);
  }
  // prlimit64 may read limits (getrlimit uses it) but not set them.
  f.DenyIf("prlimit64", SCMP_A2(SCMP_CMP_NE, 0));
  return f.Load();
}

}  // namespace ifl::program
