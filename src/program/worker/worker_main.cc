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
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/json.h"
#include "core/rng.h"
#include "program/worker/lockdown.h"
#include "program/worker/progress.h"

namespace py = pybind11;

namespace ifl::program {
std::string_view RuntimeHelperSource();  // runtime_helper.py, embedded at build time
}

namespace {

using ifl::Json;
using ifl::program::WorkerProgress;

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

 private:
  int fd_;
  std::string buffer_;
  std::size_t scanned_ = 0;
};

void WriteAll(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = write(fd, data.data(), data.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) std::_Exit(3);  // the host is gone
    data.remove_prefix(static_cast<std::size_t>(n));
  }
}

void Respond(const Json& response) {
  std::string line = response.dump(-1, ' ', false, Json::error_handler_t::replace);
  line += '\n';
  WriteAll(ifl::program::kWorkerResponseFd, line);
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
    auto sys = py::module_::import("sys");
    writer_ = py::cast(&out_, py::return_value_policy::reference);
    sys.attr("stdout") = writer_;
    sys.attr("stderr") = writer_;
    sys.attr("stdin") = py::none();
    sys.attr("__stdin__") = py::none();
  }

  Json Handle(const Json& request) {
    const std::string op = request.value("op", "");
    Json response{{"id", request.value("id", 0)}};
    if (op == "load") {
      Load(request, response);
    } else if (op == "ground") {
      Ground(request, response);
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

  // A number or a string; otherwise nullopt with `why` naming the type.
  std::optional<Json> Scalar(py::handle v, std::string* why) {
    if (PyBool_Check(v.ptr())) {
      *why = "a bool";
      return std::nullopt;
    }
    if (PyFloat_Check(v.ptr()) || PyLong_Check(v.ptr()) || py::isinstance(v, np_floating_) ||
        py::isinstance(v, np_integer_)) {
      const double d = PyFloat_AsDouble(v.ptr());
      if (d == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        *why = "a number too large for a float";
        return std::nullopt;
      }
      if (!std::isfinite(d)) {
        *why = std::isnan(d) ? "nan" : "infinite";
        return std::nullopt;
      }
      return Json(d);
    }
    if (PyUnicode_Check(v.ptr())) {
      Py_ssize_t size = 0;
      const char* s = PyUnicode_AsUTF8AndSize(v.ptr(), &size);
      if (s == nullptr) {
        PyErr_Clear();
        *why = "a string that is not valid UTF-8";
        return std::nullopt;
      }
      return Json(std::string(s, static_cast<std::size_t>(size)));
    }
    *why = "a " + std::string(Py_TYPE(v.ptr())->tp_name);
    return std::nullopt;
  }

  // One action parameter: number, string or pose ({"pose": [6]}).
  std::optional<Json> Param(py::handle v, std::string* why) {
    if (auto s = Scalar(v, why)) return s;
    if (PyObject_HasAttrString(v.ptr(), "_ifl_pose")) {
      py::object six = v.attr("_ifl_pose")();
      Json pose = Json::array();
      for (py::handle x : six) {
        auto d = Scalar(x, why);
        if (!d || !d->is_number()) {
          *why = "a pose with a bad component (" + *why + ")";
          return std::nullopt;
        }
        pose.push_back(std::move(*d));
      }
      if (pose.size() != 6) {
        *why = "a pose without 6 numbers";
        return std::nullopt;
      }
      return Json{{"pose", std::move(pose)}};
    }
    if (py::isinstance(v, np_ndarray_) && py::len(py::getattr(v, "shape")) == 0) {
      return Scalar(v.attr("item")(), why);
    }
    return std::nullopt;
  }

  py::object ToPython(const Json& v) {
    if (v.is_number()) return py::float_(v.get<double>());
    if (v.is_string()) return py::str(v.get_ref<const std::string&>());
    if (v.is_object() && v.contains("pose") && !pose_from_host_.is_none()) {
      return pose_from_host_(py::cast(v["pose"].get<std::vector<double>>()));
    }
    throw std::runtime_error("unsupported parameter " + v.dump());
  }

  // gen_plan's result as the JSON plan, or a bad_return failure.
  std::optional<Failure> ConvertPlan(py::handle result, Json& plan) {
    if (!PyList_Check(result.ptr()) && !PyTuple_Check(result.ptr())) {
      return Failure{"bad_return",
                     std::string("gen_plan returned ") + Py_TYPE(result.ptr())->tp_name +
                         "; it must return a list of Action",
                     "", 0};
    }
    std::size_t i = 0;
    for (py::handle a : result) {
      if (!py::isinstance(a, action_type_)) {
        return Failure{"bad_return",
                       "element " + std::to_string(i) + " of gen_plan's result is " +
                           Py_TYPE(a.ptr())->tp_name + ", not an Action",
                       "", 0};
      }
      py::object name_object = a.attr("name");
      if (!PyUnicode_Check(name_object.ptr())) {
        return Failure{"bad_return",
                       "action " + std::to_string(i) + " has a name that is not a string", "", 0};
      }
      Py_ssize_t name_size = 0;
      const char* name_utf8 = PyUnicode_AsUTF8AndSize(name_object.ptr(), &name_size);
      if (name_utf8 == nullptr) {
        PyErr_Clear();
        return Failure{"bad_return",
                       "action " + std::to_string(i) +
                           " has a name that is not valid UTF-8 text (a lone surrogate such as "
                           "'\\ud800')",
                       "", 0};
      }
      const std::string name(name_utf8, static_cast<std::size_t>(name_size));
      py::object params = a.attr("params");
      if (!PyList_Check(params.ptr()) && !PyTuple_Check(params.ptr()) &&
          !py::isinstance(params, np_ndarray_)) {
        return Failure{"bad_return",
                       "action " + std::to_string(i) + " ('" + name + "') has params of type " +
                           Py_TYPE(params.ptr())->tp_name + "; expected a list",
                       "", 0};
      }
      Json jparams = Json::array();
      std::size_t k = 0;
      for (py::handle p : params) {
        std::string why;
        auto value = Param(p, &why);
        if (!value) {
          return Failure{"bad_return",
                         "parameter " + std::to_string(k) + " of action " + std::to_string(i) +
                             " ('" + name + "') is " + why +
                             "; expected a number, a string or a pose",
                         "", 0};
        }
        jparams.push_back(std::move(*value));
        ++k;
      }
      plan.push_back(Json{{"name", name}, {"params", std::move(jparams)}});
      ++i;
    }
    return std::nullopt;
  }

  void Ground(const Json& request, Json& response) {
    if (!loaded_) {
      Fail(response, {"internal", "no program is loaded", "", 0});
      return;
    }
    const std::uint64_t id = request.value("id", 0ull);
    const Json& items = request.at("items");
    Json results = Json::array();
    for (std::size_t i = 0; i < items.size(); ++i) {
      g_progress->request_id.store(id, std::memory_order_relaxed);
      g_progress->item.store(items[i].value("index", i), std::memory_order_relaxed);
      g_progress->ticks.fetch_add(1, std::memory_order_release);
      const Json& item = items[i];
      Json r = Json::object();
      try {
        const Json& params = item.at("params");
        if (params.size() != arity_) {
          r = Json{{"ok", false},
                   {"error", ToJson({"internal",
                                     "expected " + std::to_string(arity_) + " parameters, got " +
                                         std::to_string(params.size()),
                                     "", 0})}};
          results.push_back(std::move(r));
          continue;
        }
        py::tuple args(arity_ + 1);
        args[0] = initial_;
        for (std::size_t k = 0; k < arity_; ++k) args[k + 1] = ToPython(params[k]);
        Seed(item.value("seed", 0ull));
        py::object result = gen_plan_(*args);
        Json plan = Json::array();
        if (auto bad = ConvertPlan(result, plan)) {
          r = Json{{"ok", false}, {"error", ToJson(*bad)}, {"stdout", out_.Take()}};
        } else {
          r = Json{{"ok", true}, {"plan", std::move(plan)}};
          (void)out_.Take();
        }
      } catch (py::error_already_set& e) {
        r = Json{{"ok", false}, {"error", ToJson(Classify(e))}, {"stdout", out_.Take()}};
      } catch (const std::exception& e) {
        r = Json{{"ok", false}, {"error", ToJson({"internal", e.what(), "", 0})}};
      }
      RestoreState();
      results.push_back(std::move(r));
    }
    response["ok"] = true;
    response["results"] = std::move(results);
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
  while (auto line = reader.Next()) {
    Json request = Json::parse(*line, nullptr, /*allow_exceptions=*/false);
    if (request.is_discarded() || !request.is_object()) {
      Respond(Json{
          {"id", 0}, {"ok", false}, {"error", {{"kind", "internal"}, {"message", "bad request"}}}});
      continue;
    }
    Respond(worker->Handle(request));
  }
  return 0;
}
