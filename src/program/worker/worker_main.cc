// instructflow-worker: one sandboxed CPython that serves the program runtime's requests.
//
// Started by WorkerProcess (program/worker_process.h) with requests on fd 0, responses on
// fd 3 and the progress page on fd 4, in a scrubbed environment. It starts the interpreter,
// imports what plan programs use, installs a C audit hook, locks itself down (lockdown.h) and
// then serves JSON lines (docs/program-runtime.md) until its input closes.
#include <fcntl.h>
#include <pybind11/embed.h>
#include <pybind11/stl.h>
#include <sys/mman.h>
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
      py::object name = a.attr("name");
      if (!PyUnicode_Check(name.ptr())) {
        return Failure{"bad_return",
                       "action " + std::to_string(i) + " has a name that is not a string", "", 0};
      }
      py::object params = a.attr("params");
      if (!PyList_Check(params.ptr()) && !PyTuple_Check(params.ptr()) &&
          !py::isinstance(params, np_ndarray_)) {
        return Failure{"bad_return",
                       "action " + std::to_string(i) + " ('" + name.cast<std::string>() +
                           "') has params of type " + Py_TYPE(params.ptr())->tp_name +
                           "; expected a list",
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
                             " ('" + name.cast<std::string>() + "') is " + why +
                             "; expected a number, a string or a pose",
                         "", 0};
        }
        jparams.push_back(std::move(*value));
        ++k;
      }
      plan.push_back(Json{{"name", name.cast<std::string>()}, {"params", std::move(jparams)}});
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
      results.push_back(std::move(r));
    }
    response["ok"] = true;
    response["results"] = std::move(results);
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

}  // namespace

int main(int argc, char** argv) {
  // The progress page, then nothing but 0..3 stays open.
  void* page = mmap(nullptr, sizeof(WorkerProgress), PROT_READ | PROT_WRITE, MAP_SHARED,
                    ifl::program::kWorkerProgressFd, 0);
  g_progress = page == MAP_FAILED ? &g_local_progress : static_cast<WorkerProgress*>(page);
  close_range(ifl::program::kWorkerProgressFd, ~0u, 0);
  clearenv();
  setenv("OPENBLAS_NUM_THREADS", "1", 1);
  setenv("OMP_NUM_THREADS", "1", 1);
  setenv("MKL_NUM_THREADS", "1", 1);

  ifl::program::LockdownOptions lock;
  lock.address_space_bytes = static_cast<std::uint64_t>(ArgValue(argc, argv, "--as-mb", 1024))
                             << 20;
  lock.cpu_seconds = static_cast<int>(ArgValue(argc, argv, "--cpu-seconds", 120));
  lock.open_files = static_cast<int>(ArgValue(argc, argv, "--open-files", 16));
  lock.response_fd = ifl::program::kWorkerResponseFd;
  const auto output_cap = static_cast<std::size_t>(ArgValue(argc, argv, "--output-bytes", 16384));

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
    worker.emplace(output_cap);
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
  if (failure.empty()) failure = ifl::program::Lockdown(lock);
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
