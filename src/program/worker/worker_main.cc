// instructflow-worker: one sandboxed CPython that serves the program runtime's requests.
//
// Started by WorkerProcess (program/worker_process.h) with requests on fd 0, responses on
// fd 3 and the progress page on fd 4, in a scrubbed environment. It starts the interpreter,
// imports what plan programs use, installs a C audit hook, locks itself down (lockdown.h) and
// then serves JSON lines (docs/program-runtime.md) until its input closes.
//
// With --zygote it is the fork server of WorkerZygote (program/worker_zygote.h): it starts
// and prepares the interpreter the same way but does not lock down; it waits on its control
// socket (fd 3) for fork requests that carry a new worker's socket and progress page, and
// each forked child installs them, locks itself down and serves as above.
#include <dirent.h>
#include <fcntl.h>
#include <pybind11/embed.h>
#include <pybind11/stl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/json.h"
#include "core/rng.h"
#include "program/worker/flat_batch.h"
#include "program/worker/lockdown.h"
#include "program/worker/progress.h"

namespace py = pybind11;

namespace ifl::program {
std::string_view RuntimeHelperSource();  // runtime_helper.py, embedded at build time
}

namespace {

using ifl::Json;
using ifl::program::WorkerProgress;
namespace flat = ifl::program::flat;

// A request's payload is at most this big (a batch of thousands of calls is a few hundred KB).
constexpr std::uint64_t kMaxRequestBytes = 256u << 20;

// ---- state shared with the embedded module ---------------------------------------------------

ifl::Rng g_rng(0);
bool g_enforce = false;
std::vector<std::string> g_read_prefixes;  // directories Python may read (its own library)
PyObject* g_violation = nullptr;           // _ifl_sandbox.SandboxViolation
WorkerProgress* g_progress = nullptr;
WorkerProgress g_local_progress;

class CappedWriter {
 public:
  explicit CappedWriter(std::size_t cap) : cap_(cap) {}
  void set_cap(std::size_t cap) { cap_ = cap; }
  std::size_t write(const std::string& s) {
    if (text_.size() < cap_) text_.append(s, 0, std::min(s.size(), cap_ - text_.size()));
    dropped_ += s.size() - std::min(s.size(), cap_ - std::min(cap_, text_.size()));
    total_ += s.size();
    return s.size();
  }
  void flush() {}
  bool isatty() const { return false; }
  std::string Take() {
    std::string out = std::move(text_);
    if (total_ > out.size()) {
      out += "\n[output truncated: " + std::to_string(total_ - out.size()) + " more bytes]";
    }
    text_.clear();
    total_ = 0;
    dropped_ = 0;
    return out;
  }

 private:
  std::size_t cap_;
  std::string text_;
  std::size_t total_ = 0;
  std::size_t dropped_ = 0;
};

PYBIND11_EMBEDDED_MODULE(_ifl_sandbox, m) {
  m.def("uniform", [](double lo, double hi) { return g_rng.Uniform(lo, hi); });
  m.def("randint", [](long long n) -> long long {
    if (n <= 0) throw py::value_error("randint needs a positive bound");
    return static_cast<long long>(g_rng.UniformInt(static_cast<std::uint64_t>(n)));
  });
  m.def("normal", [](double mean, double stddev) { return g_rng.Normal(mean, stddev); });
  py::class_<CappedWriter>(m, "CappedWriter")
      .def("write", &CappedWriter::write)
      .def("flush", &CappedWriter::flush)
      .def("isatty", &CappedWriter::isatty);
  g_violation = PyErr_NewExceptionWithDoc("_ifl_sandbox.SandboxViolation",
                                          "An operation the plan-program sandbox forbids.",
                                          PyExc_PermissionError, nullptr);
  m.attr("SandboxViolation") = py::handle(g_violation);
}

// ---- the audit hook ------------------------------------------------------------------------

constexpr const char* kDeniedEventPrefixes[] = {"os.system",
                                                "os.exec",
                                                "os.posix_spawn",
                                                "os.spawn",
                                                "os.fork",
                                                "os.forkpty",
                                                "os.kill",
                                                "os.killpg",
                                                "os.putenv",
                                                "os.unsetenv",
                                                "os.remove",
                                                "os.rename",
                                                "os.rmdir",
                                                "os.mkdir",
                                                "os.chmod",
                                                "os.chown",
                                                "os.link",
                                                "os.symlink",
                                                "os.truncate",
                                                "os.utime",
                                                "os.chdir",
                                                "os.chflags",
                                                "os.setxattr",
                                                "os.removexattr",
                                                "os.startfile",
                                                "subprocess.",
                                                "socket.",
                                                "ctypes.",
                                                "shutil.",
                                                "pty.",
                                                "sys.addaudithook",
                                                "builtins.input",
                                                "webbrowser.",
                                                "_posixsubprocess.",
                                                "mmap.",
                                                "resource.setrlimit",
                                                "fcntl.",
                                                "sys.setprofile",
                                                "sys.settrace",
                                                "sys.unraisablehook",
                                                "cpython.run_",
                                                "cpython.remove_audit"};

constexpr const char* kDeniedModules[] = {"ctypes",
                                          "_ctypes",
                                          "subprocess",
                                          "_posixsubprocess",
                                          "socket",
                                          "_socket",
                                          "ssl",
                                          "_ssl",
                                          "multiprocessing",
                                          "_multiprocessing",
                                          "signal",
                                          "_signal",
                                          "select",
                                          "selectors",
                                          "mmap",
                                          "resource",
                                          "pty",
                                          "fcntl",
                                          "termios",
                                          "asyncio",
                                          "concurrent",
                                          "urllib",
                                          "http",
                                          "ftplib",
                                          "smtplib",
                                          "telnetlib",
                                          "socketserver",
                                          "xmlrpc",
                                          "shutil",
                                          "tempfile",
                                          "webbrowser",
                                          "faulthandler",
                                          "tracemalloc",
                                          "pdb",
                                          "_ifl_worker",
                                          "instructflow",
                                          "ifl"};

int Deny(const std::string& what) {
  PyErr_SetString(g_violation != nullptr ? g_violation : PyExc_PermissionError,
                  ("blocked by sandbox: " + what).c_str());
  return -1;
}

std::optional<std::string> StrOf(PyObject* o) {
  if (o == nullptr) return std::nullopt;
  if (PyUnicode_Check(o)) {
    const char* s = PyUnicode_AsUTF8(o);
    if (s == nullptr) {
      PyErr_Clear();
      return std::nullopt;
    }
    return std::string(s);
  }
  if (PyBytes_Check(o)) return std::string(PyBytes_AsString(o));
  return std::nullopt;
}

bool Readable(const std::optional<std::string>& path) {
  if (!path) return true;                                // an already open descriptor
  if (path->empty() || (*path)[0] != '/') return false;  // relative to "/" is not allowed either
  if (path->find("/../") != std::string::npos || path->ends_with("/..")) return false;
  for (const std::string& prefix : g_read_prefixes) {
    if (path->size() >= prefix.size() && path->compare(0, prefix.size(), prefix) == 0 &&
        (path->size() == prefix.size() || (*path)[prefix.size()] == '/')) {
      return true;
    }
  }
  return false;
}

int AuditHook(const char* event, PyObject* args, void*) {
  if (!g_enforce) return 0;
  const std::string_view ev(event);
  if (ev == "open") {
    // (path, mode, flags)
    PyObject* path = PyTuple_Size(args) > 0 ? PyTuple_GetItem(args, 0) : nullptr;
    PyObject* mode = PyTuple_Size(args) > 1 ? PyTuple_GetItem(args, 1) : nullptr;
    PyObject* flags = PyTuple_Size(args) > 2 ? PyTuple_GetItem(args, 2) : nullptr;
    const auto p = StrOf(path);
    if (flags != nullptr && PyLong_Check(flags)) {
      const long f = PyLong_AsLong(flags);
      if (f & (O_WRONLY | O_RDWR | O_CREAT | O_TRUNC | O_APPEND)) {
        return Deny("opening " + p.value_or("a file") + " for writing");
      }
    }
    if (const auto m = StrOf(mode); m && m->find_first_of("wax+") != std::string::npos) {
      return Deny("opening " + p.value_or("a file") + " for writing");
    }
    if (path != nullptr && path != Py_None && !PyLong_Check(path) && !p) {
      return Deny("opening a file by an unusual path object");
    }
    if (!Readable(p)) return Deny("reading " + *p);
    return 0;
  }
  if (ev == "os.listdir" || ev == "os.scandir") {
    PyObject* path = PyTuple_Size(args) > 0 ? PyTuple_GetItem(args, 0) : nullptr;
    const auto p = StrOf(path);
    if (path == nullptr || path == Py_None || !p || !Readable(p)) {
      return Deny(std::string(ev) + "(" + p.value_or(".") + ")");
    }
    return 0;
  }
  if (ev == "import") {
    const auto name = StrOf(PyTuple_Size(args) > 0 ? PyTuple_GetItem(args, 0) : nullptr);
    if (name) {
      for (const char* denied : kDeniedModules) {
        const std::string_view d(denied);
        if (*name == d || (name->starts_with(d) && (*name)[d.size()] == '.')) {
          return Deny("import " + *name);
        }
      }
    }
    return 0;
  }
  for (const char* prefix : kDeniedEventPrefixes) {
    if (ev.starts_with(prefix)) return Deny(std::string(ev));
  }
  return 0;
}

// ---- protocol I/O --------------------------------------------------------------------------

class LineReader {
 public:
  explicit LineReader(int fd) : fd_(fd) {}
  // The next line without its newline; nullopt at end of input.
  std::optional<std::string> Next() {
    for (;;) {
      const auto nl = buffer_.find('\n', scanned_);
      if (nl != std::string::npos) {
        std::string line = buffer_.substr(0, nl);
        buffer_.erase(0, nl + 1);
        scanned_ = 0;
        return line;
      }
      scanned_ = buffer_.size();
      char chunk[1 << 16];
      const ssize_t n = read(fd_, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return std::nullopt;
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

  // The next `size` bytes into `out`; false at end of input.
  bool Exact(std::size_t size, std::string& out) {
    while (buffer_.size() < size) {
      char chunk[1 << 16];
      const ssize_t n = read(fd_, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
    out.assign(buffer_, 0, size);
    buffer_.erase(0, size);
    scanned_ = 0;
    return true;
  }

 private:
  int fd_;
  std::string buffer_;
  std::size_t scanned_ = 0;
};

// The response line and, when there is one, its payload ("bytes" gives its size), in one
// system call.
void Respond(Json response, std::string_view payload = {}) {
  if (!payload.empty()) response["bytes"] = payload.size();
  std::string line = response.dump(-1, ' ', false, Json::error_handler_t::replace);
  line += '\n';
  std::string_view parts[2] = {line, payload};
  while (!parts[0].empty() || !parts[1].empty()) {
    iovec iov[2] = {{const_cast<char*>(parts[0].data()), parts[0].size()},
                    {const_cast<char*>(parts[1].data()), parts[1].size()}};
    const ssize_t n = writev(ifl::program::kWorkerResponseFd, iov, 2);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) std::_Exit(3);  // the host is gone
    auto written = static_cast<std::size_t>(n);
    for (std::string_view& part : parts) {
      const std::size_t k = std::min(written, part.size());
      part.remove_prefix(k);
      written -= k;
    }
  }
}

// ---- the interpreter side ------------------------------------------------------------------

struct Failure {
  std::string kind;
  std::string message;
  std::string traceback;
  int line = 0;
};

Json ToJson(const Failure& f) {
  return Json{
      {"kind", f.kind}, {"message", f.message}, {"traceback", f.traceback}, {"line", f.line}};
}

class Worker {
 public:
  explicit Worker(std::size_t output_cap) : out_(output_cap) {}
  void SetOutputCap(std::size_t cap) { out_.set_cap(cap); }

  void Init() {
    helper_ = py::dict();
    // A private copy of the builtins: a program that overrides builtins.isinstance or len
    // must not change how its results are checked.
    helper_["__builtins__"] = py::module_::import("builtins").attr("__dict__").attr("copy")();
    const std::string helper_src(ifl::program::RuntimeHelperSource());
    py::exec(py::str(helper_src), helper_);
    json_loads_ = py::module_::import("json").attr("loads");
    random_seed_ = py::module_::import("random").attr("seed");
    np_seed_ = py::module_::import("numpy").attr("random").attr("seed");
    np_floating_ = py::module_::import("numpy").attr("floating");
    np_integer_ = py::module_::import("numpy").attr("integer");
    np_ndarray_ = py::module_::import("numpy").attr("ndarray");
    invalid_ = helper_["Invalid"];
    name_attr_ = py::str("name");
    params_attr_ = py::str("params");
    auto sys = py::module_::import("sys");
    writer_ = py::cast(&out_, py::return_value_policy::reference);
    sys.attr("stdout") = writer_;
    sys.attr("stderr") = writer_;
    sys.attr("stdin") = py::none();
    sys.attr("__stdin__") = py::none();
  }

  // One request (`payload`: the bytes that followed its line); a `ground` answer's payload
  // goes to `answer`.
  Json Handle(const Json& request, std::string_view payload, flat::Writer& answer) {
    const std::string op = request.value("op", "");
    Json response{{"id", request.value("id", 0)}};
    answer.Clear();
    if (op == "load") {
      Load(request, response);
    } else if (op == "ground") {
      Ground(request, payload, response, answer);
    } else if (op == "ping") {
      response["ok"] = true;
    } else {
      response["ok"] = false;
      response["error"] = ToJson({"internal", "unknown op '" + op + "'", "", 0});
    }
    return response;
  }

 private:
  Failure Classify(py::error_already_set& e) {
    Failure f;
    if (e.matches(PyExc_MemoryError)) {
      f.kind = "memory";
    } else if (e.matches(PyExc_PermissionError)) {
      f.kind = "forbidden";
    } else if (e.matches(PyExc_SyntaxError)) {
      f.kind = "syntax";
    } else if (e.matches(invalid_)) {
      f.kind = py::str(e.value().attr("kind"));
      f.message = py::str(e.value());
      return f;
    } else {
      f.kind = "exception";
    }
    try {
      py::object tb = e.trace() ? py::reinterpret_borrow<py::object>(e.trace()) : py::none();
      py::tuple t = helper_["format_exception"](e.value(), tb);
      f.message = py::str(t[0]);
      f.traceback = py::str(t[1]);
      f.line = t[2].cast<int>();
    } catch (py::error_already_set& inner) {
      f.message = e.what();
    }
    if (f.kind == "memory" && f.message.empty()) f.message = "MemoryError";
    return f;
  }

  void Seed(std::uint64_t seed) {
    g_rng = ifl::Rng(seed);
    if (uses_random_) {
      random_seed_(seed);
      np_seed_(static_cast<std::uint32_t>(seed & 0xffffffffu));
    }
  }

  void Fail(Json& response, const Failure& f) {
    response["ok"] = false;
    response["error"] = ToJson(f);
    response["stdout"] = out_.Take();
  }

  void Load(const Json& request, Json& response) {
    if (loaded_) {
      Fail(response, {"internal", "a program is already loaded in this worker", "", 0});
      return;
    }
    const std::string api = request.value("api", "");
    const std::string code = request.value("code", "");
    const std::string state = request.value("state", Json::object()).dump();
    uses_random_ = code.find("random") != std::string::npos;
    Seed(0);
    py::module_ builtins = py::module_::import("builtins");
    try {
      ns_ = py::dict();
      ns_["__builtins__"] = builtins;
      ns_["__name__"] = "__plan__";
      helper_["register_source"]("<api>", api);
      builtins.attr("exec")(builtins.attr("compile")(api, "<api>", "exec"), ns_);
      action_type_ = ns_["Action"];
      initial_ = ns_["_ifl_initial"](json_loads_(state));
      if (ns_.contains("_ifl_pose_from_host")) pose_from_host_ = ns_["_ifl_pose_from_host"];
    } catch (py::error_already_set& e) {
      Failure f = Classify(e);
      f.kind = "internal";
      f.message = "the domain API failed to load: " + f.message;
      Fail(response, f);
      return;
    }
    try {
      helper_["register_source"]("<program>", code);
      py::object compiled = builtins.attr("compile")(code, "<program>", "exec");
      builtins.attr("exec")(compiled, ns_);
      py::list names = helper_["parameter_names"](ns_);
      gen_plan_ = ns_["gen_plan"];
      Seed(0);
      py::object domain = ns_["gen_domain"](initial_);
      py::list described = helper_["describe_domain"](domain, names);
      Json entries = Json::array();
      for (py::handle item : described) {
        py::tuple t = py::reinterpret_borrow<py::tuple>(item);
        Json entry = PyToDescription(t[1]);
        entry["name"] = py::str(t[0]).cast<std::string>();
        entries.push_back(std::move(entry));
      }
      arity_ = py::len(names);
      state_ = helper_["snapshot_state"](ns_);
      loaded_ = true;
      response["ok"] = true;
      response["domain"] = std::move(entries);
      response["stdout"] = out_.Take();
    } catch (py::error_already_set& e) {
      Fail(response, Classify(e));
    } catch (const DescribeError& e) {
      Fail(response, {"invalid", e.message, "", 0});
    }
  }

  struct DescribeError {
    std::string message;
  };

  // A sampler's _ifl_describe() dict as JSON (checked further by the host).
  Json PyToDescription(py::handle d) {
    if (!py::isinstance<py::dict>(d)) throw DescribeError{"a sampler described itself oddly"};
    Json out = Json::object();
    for (auto [k, v] : py::reinterpret_borrow<py::dict>(d)) {
      const std::string key = py::str(k);
      if (py::isinstance<py::str>(v)) {
        out[key] = v.cast<std::string>();
      } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v) ||
                 py::isinstance(v, np_ndarray_)) {
        Json values = Json::array();
        std::size_t i = 0;
        for (py::handle x : v) {
          std::string why;
          auto value = Scalar(x, &why);
          if (!value) {
            throw DescribeError{"value " + std::to_string(i) + " of a DiscreteSampler is " + why +
                                "; values must be numbers or strings"};
          }
          values.push_back(std::move(*value));
          ++i;
        }
        out[key] = std::move(values);
      } else {
        std::string why;
        auto value = Scalar(v, &why);
        if (!value) throw DescribeError{"sampler field '" + key + "' is " + why};
        out[key] = std::move(*value);
      }
    }
    return out;
  }

  enum class ScalarKind { kNone, kNumber, kString };

  // A number (into `d`) or a string (into `s`); otherwise kNone with `why` naming the type.
  ScalarKind ScalarOf(py::handle v, double& d, std::string_view& s, std::string* why) {
    if (PyFloat_CheckExact(v.ptr())) {
      d = PyFloat_AS_DOUBLE(v.ptr());
      if (std::isfinite(d)) return ScalarKind::kNumber;
    }
    if (PyBool_Check(v.ptr())) {
      *why = "a bool";
      return ScalarKind::kNone;
    }
    if (PyFloat_Check(v.ptr()) || PyLong_Check(v.ptr()) || py::isinstance(v, np_floating_) ||
        py::isinstance(v, np_integer_)) {
      d = PyFloat_AsDouble(v.ptr());
      if (d == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        *why = "a number too large for a float";
        return ScalarKind::kNone;
      }
      if (!std::isfinite(d)) {
        *why = std::isnan(d) ? "nan" : "infinite";
        return ScalarKind::kNone;
      }
      return ScalarKind::kNumber;
    }
    if (PyUnicode_Check(v.ptr())) {
      Py_ssize_t size = 0;
      const char* text = PyUnicode_AsUTF8AndSize(v.ptr(), &size);
      if (text == nullptr) {
        PyErr_Clear();
        *why = "a string that is not valid UTF-8";
        return ScalarKind::kNone;
      }
      s = std::string_view(text, static_cast<std::size_t>(size));
      return ScalarKind::kString;
    }
    *why = "a " + std::string(Py_TYPE(v.ptr())->tp_name);
    return ScalarKind::kNone;
  }

  // A number or a string as JSON (gen_domain's descriptions); otherwise nullopt with `why`.
  std::optional<Json> Scalar(py::handle v, std::string* why) {
    double d = 0;
    std::string_view s;
    switch (ScalarOf(v, d, s, why)) {
      case ScalarKind::kNumber:
        return Json(d);
      case ScalarKind::kString:
        return Json(std::string(s));
      case ScalarKind::kNone:
        break;
    }
    return std::nullopt;
  }

  // A number or a string into the flat response; false with `why` otherwise.
  bool WriteScalar(py::handle v, flat::Writer& w, std::string* why) {
    double d = 0;
    std::string_view s;
    switch (ScalarOf(v, d, s, why)) {
      case ScalarKind::kNumber:
        w.U8(static_cast<std::uint8_t>(flat::Tag::kNumber));
        w.F64(d);
        return true;
      case ScalarKind::kString:
        w.U8(static_cast<std::uint8_t>(flat::Tag::kString));
        w.Str(s);
        return true;
      case ScalarKind::kNone:
        break;
    }
    return false;
  }

  // One action parameter into the flat response: a number, a string or a pose (an object with
  // _ifl_pose() giving 6 numbers); false with `why` otherwise.
  bool WriteParam(py::handle v, flat::Writer& w, std::string* why) {
    if (WriteScalar(v, w, why)) return true;
    if (PyObject_HasAttrString(v.ptr(), "_ifl_pose")) {
      py::object six = v.attr("_ifl_pose")();
      double pose[6];
      std::size_t n = 0;
      for (py::handle x : six) {
        double d = 0;
        std::string_view s;
        if (ScalarOf(x, d, s, why) != ScalarKind::kNumber) {
          *why = "a pose with a bad component (" + *why + ")";
          return false;
        }
        if (n < 6) pose[n] = d;
        ++n;
      }
      if (n != 6) {
        *why = "a pose without 6 numbers";
        return false;
      }
      w.U8(static_cast<std::uint8_t>(flat::Tag::kPose));
      for (double d : pose) w.F64(d);
      return true;
    }
    if (py::isinstance(v, np_ndarray_) && py::len(py::getattr(v, "shape")) == 0) {
      return WriteScalar(v.attr("item")(), w, why);
    }
    return false;
  }

  // The elements of a 1-d contiguous float64 numpy array (what pose.point and np.array([...])
  // give) straight from its buffer, as numbers; false, with nothing written, for any other
  // array or one holding a non-finite value (the element-wise path then says which).
  bool WriteFloatArray(py::handle a, flat::Writer& w, std::uint32_t& count) {
    if (Py_TYPE(a.ptr()) != reinterpret_cast<PyTypeObject*>(np_ndarray_.ptr())) return false;
    Py_buffer view;
    if (PyObject_GetBuffer(a.ptr(), &view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) != 0) {
      PyErr_Clear();
      return false;
    }
    const std::string_view format = view.format != nullptr ? view.format : "";
    bool ok = view.ndim == 1 && view.itemsize == sizeof(double) &&
              (format == "d" || format == "<d" || format == "=d");
    const std::size_t n = ok ? static_cast<std::size_t>(view.len) / sizeof(double) : 0;
    const char* bytes = static_cast<const char*>(view.buf);
    for (std::size_t j = 0; ok && j < n; ++j) {
      double d;
      std::memcpy(&d, bytes + j * sizeof d, sizeof d);
      ok = std::isfinite(d);
    }
    if (ok) {
      for (std::size_t j = 0; j < n; ++j) {
        double d;
        std::memcpy(&d, bytes + j * sizeof d, sizeof d);
        w.U8(static_cast<std::uint8_t>(flat::Tag::kNumber));
        w.F64(d);
      }
      count = static_cast<std::uint32_t>(n);
    }
    PyBuffer_Release(&view);
    return ok;
  }

  py::object Attr(py::handle o, const py::str& name) {
    PyObject* v = PyObject_GetAttr(o.ptr(), name.ptr());
    if (v == nullptr) throw py::error_already_set();
    return py::reinterpret_steal<py::object>(v);
  }

  // gen_plan's result into the flat response (u32 actions, then each action), or a
  // bad_return failure (the caller discards what was written).
  std::optional<Failure> ConvertPlan(py::handle result, flat::Writer& w) {
    if (!PyList_Check(result.ptr()) && !PyTuple_Check(result.ptr())) {
      return Failure{"bad_return",
                     std::string("gen_plan returned ") + Py_TYPE(result.ptr())->tp_name +
                         "; it must return a list of Action",
                     "", 0};
    }
    const std::size_t actions_at = w.Placeholder();
    std::uint32_t i = 0;
    for (py::handle a : result) {
      if (!py::isinstance(a, action_type_)) {
        return Failure{"bad_return",
                       "element " + std::to_string(i) + " of gen_plan's result is " +
                           Py_TYPE(a.ptr())->tp_name + ", not an Action",
                       "", 0};
      }
      py::object name = Attr(a, name_attr_);
      if (!PyUnicode_Check(name.ptr())) {
        return Failure{"bad_return",
                       "action " + std::to_string(i) + " has a name that is not a string", "", 0};
      }
      Py_ssize_t name_size = 0;
      const char* name_text = PyUnicode_AsUTF8AndSize(name.ptr(), &name_size);
      if (name_text == nullptr) {
        PyErr_Clear();
        return Failure{"bad_return",
                       "action " + std::to_string(i) +
                           " has a name that is not valid UTF-8 text (a lone surrogate such as "
                           "'\\ud800')",
                       "", 0};
      }
      const std::string_view name_view(name_text, static_cast<std::size_t>(name_size));
      py::object params = Attr(a, params_attr_);
      if (!PyList_Check(params.ptr()) && !PyTuple_Check(params.ptr()) &&
          !py::isinstance(params, np_ndarray_)) {
        return Failure{"bad_return",
                       "action " + std::to_string(i) + " ('" + std::string(name_view) +
                           "') has params of type " + Py_TYPE(params.ptr())->tp_name +
                           "; expected a list",
                       "", 0};
      }
      w.Str(name_view);
      const std::size_t params_at = w.Placeholder();
      std::uint32_t k = 0;
      if (!WriteFloatArray(params, w, k)) {
        for (py::handle p : params) {
          std::string why;
          if (!WriteParam(p, w, &why)) {
            return Failure{"bad_return",
                           "parameter " + std::to_string(k) + " of action " + std::to_string(i) +
                               " ('" + std::string(name_view) + "') is " + why +
                               "; expected a number, a string or a pose",
                           "", 0};
          }
          ++k;
        }
      }
      w.Patch(params_at, k);
      ++i;
    }
    w.Patch(actions_at, i);
    return std::nullopt;
  }

  static void WriteFailure(flat::Writer& w, const Failure& f, std::string_view printed) {
    w.U8(static_cast<std::uint8_t>(flat::Status::kError));
    w.Str(f.kind);
    w.Str(f.message);
    w.Str(f.traceback);
    w.I32(f.line);
    w.Str(printed);
  }

  struct MalformedRequest {};

  // One parameter of the host's request (MalformedRequest if the bytes are not one).
  py::object ReadParam(flat::Reader& in) {
    std::uint8_t tag = 0;
    if (!in.U8(tag)) throw MalformedRequest{};
    switch (static_cast<flat::Tag>(tag)) {
      case flat::Tag::kNumber: {
        double d = 0;
        if (!in.F64(d)) throw MalformedRequest{};
        return py::reinterpret_steal<py::object>(PyFloat_FromDouble(d));
      }
      case flat::Tag::kString: {
        std::string_view s;
        if (!in.Str(s)) throw MalformedRequest{};
        return py::str(s.data(), s.size());
      }
      case flat::Tag::kPose: {
        std::vector<double> v(6);
        for (double& x : v) {
          if (!in.F64(x)) throw MalformedRequest{};
        }
        if (pose_from_host_.is_none()) throw MalformedRequest{};
        return pose_from_host_(py::cast(v));
      }
    }
    throw MalformedRequest{};
  }

  // The `ground` request: its calls in `payload` (flat_batch.h), answered in `answer` the
  // same way; gen_plan runs in this loop, one call after the other.
  void Ground(const Json& request, std::string_view payload, Json& response, flat::Writer& answer) {
    if (!loaded_) {
      Fail(response, {"internal", "no program is loaded", "", 0});
      return;
    }
    const std::uint64_t id = request.value("id", 0ull);
    flat::Reader in(payload);
    std::uint32_t magic = 0;
    std::uint32_t count = 0;
    std::uint32_t arity = 0;
    if (!in.U32(magic) || magic != flat::kRequestMagic || !in.U32(count) || !in.U32(arity) ||
        count > in.remaining() / flat::kMinCallBytes || arity != arity_) {
      Fail(response, {"internal", "malformed ground request", "", 0});
      return;
    }
    answer.Clear();
    answer.U32(flat::kResponseMagic);
    answer.U32(count);
    std::vector<PyObject*> args(arity_ + 1, nullptr);
    args[0] = initial_.ptr();
    std::vector<py::object> values(arity_);
    std::int64_t busy_ns = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
      std::uint64_t index = 0;
      std::uint64_t seed = 0;
      if (!in.U64(index) || !in.U64(seed)) {
        Fail(response, {"internal", "malformed ground request", "", 0});
        answer.Clear();
        return;
      }
      g_progress->request_id.store(id, std::memory_order_relaxed);
      g_progress->item.store(index, std::memory_order_relaxed);
      g_progress->ticks.fetch_add(1, std::memory_order_release);
      const std::int64_t t0 = MonotonicNs();
      const std::size_t start = answer.size();
      try {
        for (std::size_t k = 0; k < arity_; ++k) {
          values[k] = ReadParam(in);
          args[k + 1] = values[k].ptr();
        }
        Seed(seed);
        PyObject* result = PyObject_Vectorcall(gen_plan_.ptr(), args.data(), arity_ + 1, nullptr);
        if (result == nullptr) throw py::error_already_set();
        const py::object plan = py::reinterpret_steal<py::object>(result);
        answer.U8(static_cast<std::uint8_t>(flat::Status::kPlan));
        if (auto bad = ConvertPlan(plan, answer)) {
          answer.Truncate(start);
          WriteFailure(answer, *bad, out_.Take());
        } else {
          (void)out_.Take();
        }
      } catch (const MalformedRequest&) {
        Fail(response, {"internal", "malformed ground request", "", 0});
        answer.Clear();
        return;
      } catch (py::error_already_set& e) {
        answer.Truncate(start);
        const Failure f = Classify(e);
        WriteFailure(answer, f, out_.Take());
      } catch (const std::exception& e) {
        answer.Truncate(start);
        WriteFailure(answer, {"internal", e.what(), "", 0}, out_.Take());
      }
      RestoreState();
      busy_ns += MonotonicNs() - t0;
    }
    if (!in.done()) {
      Fail(response, {"internal", "malformed ground request", "", 0});
      answer.Clear();
      return;
    }
    response["ok"] = true;
    response["busy_ns"] = busy_ns;
  }

  static std::int64_t MonotonicNs() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
  }

  // Every call starts from the module state the load left (runtime_helper.restore_state): a
  // module-level counter or list a call changes is put back, so a sample's result never
  // depends on which calls the same worker ran before it (--threads, --batch).
  void RestoreState() {
    try {
      (void)helper_["restore_state"](ns_, state_);
    } catch (py::error_already_set&) {
    }
  }

  CappedWriter out_;
  py::object writer_;
  py::dict helper_;
  py::dict ns_;
  py::object json_loads_, random_seed_, np_seed_, np_floating_, np_integer_, np_ndarray_;
  py::object invalid_;
  py::str name_attr_, params_attr_;
  py::object action_type_ = py::none();
  py::object initial_ = py::none();
  py::object pose_from_host_ = py::none();
  py::object gen_plan_ = py::none();
  py::object state_ = py::none();  // snapshot_state() after the load
  std::size_t arity_ = 0;
  bool loaded_ = false;
  bool uses_random_ = false;
};

long ArgValue(int argc, char** argv, std::string_view name, long fallback) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (argv[i] == name) return std::strtol(argv[i + 1], nullptr, 10);
  }
  return fallback;
}

bool HasFlag(int argc, char** argv, std::string_view name) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i] == name) return true;
  }
  return false;
}

// What one worker is given: its lockdown and its print() cap.
struct WorkerSetup {
  ifl::program::LockdownOptions lock;
  std::size_t output_cap = 16384;
};

int ThreadCount() {
  DIR* dir = opendir("/proc/self/task");
  if (dir == nullptr) return -1;
  int n = 0;
  while (const dirent* e = readdir(dir)) {
    if (e->d_name[0] != '.') ++n;
  }
  closedir(dir);
  return n;
}

void MapProgress() {
  void* page = mmap(nullptr, sizeof(WorkerProgress), PROT_READ | PROT_WRITE, MAP_SHARED,
                    ifl::program::kWorkerProgressFd, 0);
  g_progress = page == MAP_FAILED ? &g_local_progress : static_cast<WorkerProgress*>(page);
  close_range(ifl::program::kWorkerProgressFd, ~0u, 0);
}

void SendPacket(int fd, const Json& j) {
  const std::string text = j.dump(-1, ' ', false, Json::error_handler_t::replace);
  while (send(fd, text.data(), text.size(), MSG_NOSIGNAL) < 0 && errno == EINTR) {
  }
}

// ---- the fork server -------------------------------------------------------------------------

// In the forked worker: wait to be adopted by the host (the zygote's parent, a child
// subreaper) once the intermediate process has exited, tie its life to the host's, and put
// its own socket and progress page on fds 0/3/4. Everything else (the control socket, the
// zygote's pipe) is closed.
void BecomeForkedWorker(pid_t host, pid_t intermediate, int sock, int memfd) {
  PyOS_AfterFork_Child();
  for (int i = 0; getppid() == intermediate; ++i) {
    if (i > 200000) _exit(126);  // never adopted
    usleep(10);
  }
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != host) _exit(127);  // the host died meanwhile
  const int s = fcntl(sock, F_DUPFD, 10);
  const int m = fcntl(memfd, F_DUPFD, 10);
  if (s < 0 || m < 0) _exit(127);
  if (dup2(s, ifl::program::kWorkerRequestFd) < 0 || dup2(s, ifl::program::kWorkerResponseFd) < 0 ||
      dup2(m, ifl::program::kWorkerProgressFd) < 0) {
    _exit(127);
  }
  close_range(ifl::program::kWorkerProgressFd + 1, ~0u, 0);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
}

// Serves fork requests on the control socket (fd 3). Each is one packet: JSON limits plus
// SCM_RIGHTS [socket, progress memfd]; the answer is {"pid": N} or {"error": "..."}. Returns
// the setup in the forked worker; in the zygote it returns nullopt when the host closes the
// socket. The zygote never runs model code: it only parses the host's packets.
std::optional<WorkerSetup> ServeForks(Worker& worker) {
  const int ctl = ifl::program::kWorkerResponseFd;
  const pid_t host = getppid();
  for (;;) {
    char data[4096];
    alignas(cmsghdr) char control[CMSG_SPACE(2 * sizeof(int))];
    iovec iov{data, sizeof data};
    msghdr msg{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    const ssize_t n = recvmsg(ctl, &msg, MSG_CMSG_CLOEXEC);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::nullopt;
    std::vector<int> fds;
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_RIGHTS) {
        const std::size_t count = (c->cmsg_len - CMSG_LEN(0)) / sizeof(int);
        for (std::size_t i = 0; i < count; ++i) {
          int fd;
          std::memcpy(&fd, CMSG_DATA(c) + i * sizeof(int), sizeof fd);
          fds.push_back(fd);
        }
      }
    }
    auto close_all = [&] {
      for (int fd : fds) close(fd);
    };
    const Json request =
        Json::parse(std::string_view(data, static_cast<std::size_t>(n)), nullptr, false);
    if (fds.size() != 2 || (msg.msg_flags & (MSG_TRUNC | MSG_CTRUNC)) != 0 ||
        request.is_discarded() || !request.is_object()) {
      close_all();
      SendPacket(ctl, Json{{"error", "malformed fork request"}});
      continue;
    }
    WorkerSetup setup;
    setup.lock.address_space_bytes = request.value("as_mb", 1024ull) << 20;
    setup.lock.cpu_seconds = request.value("cpu_seconds", 120);
    setup.lock.open_files = request.value("open_files", 16);
    setup.lock.response_fd = ifl::program::kWorkerResponseFd;
    setup.output_cap = request.value("output_bytes", std::size_t{16384});

    int pid_pipe[2];
    if (pipe2(pid_pipe, O_CLOEXEC) != 0) {
      close_all();
      SendPacket(ctl, Json{{"error", std::string("pipe: ") + std::strerror(errno)}});
      continue;
    }
    PyOS_BeforeFork();
    const pid_t intermediate = fork();
    if (intermediate == 0) {
      // A short-lived intermediate, so that the worker is adopted by the host.
      const pid_t self = getpid();
      const pid_t child = fork();
      if (child == 0) {
        BecomeForkedWorker(host, self, fds[0], fds[1]);
        worker.SetOutputCap(setup.output_cap);
        return setup;
      }
      const ssize_t w = write(pid_pipe[1], &child, sizeof child);
      _exit(child > 0 && w == sizeof child ? 0 : 1);
    }
    PyOS_AfterFork_Parent();
    close_all();
    close(pid_pipe[1]);
    pid_t child = -1;
    bool got = false;
    if (intermediate > 0) {
      ssize_t r;
      while ((r = read(pid_pipe[0], &child, sizeof child)) < 0 && errno == EINTR) {
      }
      got = r == sizeof child && child > 0;
      int status = 0;
      while (waitpid(intermediate, &status, 0) < 0 && errno == EINTR) {
      }
    }
    close(pid_pipe[0]);
    // The intermediate has been reaped, so the worker is the host's child by now.
    if (got) {
      SendPacket(ctl, Json{{"pid", child}});
    } else {
      SendPacket(ctl, Json{{"error", std::string("fork: ") + std::strerror(errno)}});
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const bool zygote = HasFlag(argc, argv, "--zygote");
  if (zygote) {
    close_range(ifl::program::kWorkerResponseFd + 1, ~0u, 0);  // only the control socket
  } else {
    MapProgress();  // the progress page, then nothing but 0..3 stays open
  }
  clearenv();
  setenv("OPENBLAS_NUM_THREADS", "1", 1);
  setenv("OMP_NUM_THREADS", "1", 1);
  setenv("MKL_NUM_THREADS", "1", 1);

  WorkerSetup setup;
  setup.lock.address_space_bytes = static_cast<std::uint64_t>(ArgValue(argc, argv, "--as-mb", 1024))
                                   << 20;
  setup.lock.cpu_seconds = static_cast<int>(ArgValue(argc, argv, "--cpu-seconds", 120));
  setup.lock.open_files = static_cast<int>(ArgValue(argc, argv, "--open-files", 16));
  setup.lock.response_fd = ifl::program::kWorkerResponseFd;
  setup.output_cap = static_cast<std::size_t>(ArgValue(argc, argv, "--output-bytes", 16384));

  PySys_AddAuditHook(AuditHook, nullptr);
  PyConfig config;
  PyConfig_InitIsolatedConfig(&config);
  config.install_signal_handlers = 0;
  config.use_hash_seed = 1;
  config.hash_seed = 0;
  config.write_bytecode = 0;
  config.site_import = 1;
  config.user_site_directory = 0;
  config.buffered_stdio = 0;
  PyConfig_SetString(&config, &config.program_name, L"instructflow-worker");
  py::scoped_interpreter interpreter(&config, 0, nullptr, false);

  std::optional<Worker> worker;
  std::string failure;
  try {
    auto sys = py::module_::import("sys");
    for (const char* m :
         {"numpy", "math", "json", "random", "linecache", "traceback", "typing", "types",
          "collections", "itertools", "functools", "dataclasses", "copy", "_ifl_sandbox"}) {
      py::module_::import(m);
    }
    for (py::handle p : sys.attr("path")) {
      const std::string s = py::str(p);
      if (!s.empty() && s[0] == '/') g_read_prefixes.push_back(s);
    }
    worker.emplace(setup.output_cap);
    worker->Init();
    // Modules imported on the way (numpy imports ctypes) must not be reachable by name.
    py::dict modules = sys.attr("modules");
    std::vector<std::string> drop;
    for (auto [k, v] : modules) {
      const std::string name = py::str(k);
      for (const char* denied : kDeniedModules) {
        const std::string_view d(denied);
        if (name == d || (name.starts_with(d) && name[d.size()] == '.')) drop.push_back(name);
      }
    }
    for (const std::string& name : drop) PyDict_DelItemString(modules.ptr(), name.c_str());
    py::module_::import("os").attr("environ").attr("clear")();
  } catch (const std::exception& e) {
    failure = std::string("worker initialisation failed: ") + e.what();
  }

  if (zygote) {
    // fork() copies only the calling thread: a template with threads would give broken
    // workers, so refuse to serve.
    if (failure.empty() && ThreadCount() != 1) {
      failure = "the zygote has " + std::to_string(ThreadCount()) + " threads; it must have one";
    }
    const int ctl = ifl::program::kWorkerResponseFd;
    if (!failure.empty()) {
      SendPacket(ctl, Json{{"ready", false}, {"error", failure}});
      return 2;
    }
    SendPacket(ctl, Json{{"ready", true}, {"pid", getpid()}});
    auto forked = ServeForks(*worker);
    if (!forked) return 0;  // the zygote, at the host's end
    setup = *forked;
    MapProgress();
  }

  if (failure.empty()) failure = ifl::program::Lockdown(setup.lock);
  g_enforce = true;
  if (!failure.empty()) {
    Respond(Json{{"ready", false}, {"error", failure}});
    return 2;
  }
  Respond(Json{{"ready", true}, {"pid", getpid()}});

  LineReader reader(ifl::program::kWorkerRequestFd);
  std::string payload;
  flat::Writer answer;
  while (auto line = reader.Next()) {
    Json request = Json::parse(*line, nullptr, /*allow_exceptions=*/false);
    if (request.is_discarded() || !request.is_object()) {
      Respond(Json{
          {"id", 0}, {"ok", false}, {"error", {{"kind", "internal"}, {"message", "bad request"}}}});
      continue;
    }
    payload.clear();
    if (request.contains("bytes")) {
      const Json& size = request["bytes"];
      if (!size.is_number_unsigned() || size.get<std::uint64_t>() > kMaxRequestBytes) {
        Respond(Json{{"id", request.value("id", 0)},
                     {"ok", false},
                     {"error", {{"kind", "internal"}, {"message", "bad request size"}}}});
        continue;
      }
      if (!reader.Exact(size.get<std::size_t>(), payload)) break;
    }
    const Json response = worker->Handle(request, payload, answer);
    Respond(response, answer.data());
  }
  return 0;
}
