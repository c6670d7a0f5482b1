#include "python/py_provider.h"

#include <fmt/core.h>

#include <chrono>

#include "llm/chat.h"
#include "llm/message.h"
#include "python/json_convert.h"

namespace ifl::python {

namespace {

// "ValueError: boom" (the exception's type and text, one line).
std::string ExceptionLine(const py::error_already_set& e) {
  std::string type = "exception";
  std::string text;
  try {
    type = py::str(e.type().attr("__name__")).cast<std::string>();
    text = py::str(e.value()).cast<std::string>();
  } catch (const py::error_already_set&) {
  }
  std::string line = text.empty() ? type : type + ": " + text;
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return line;
}

}  // namespace

std::string CallableName(py::handle callable) {
  for (const char* attr : {"__qualname__", "__name__"}) {
    if (py::hasattr(callable, attr)) {
      py::object name = callable.attr(attr);
      if (py::isinstance<py::str>(name)) return name.cast<std::string>();
    }
  }
  return py::str(py::type::handle_of(callable).attr("__name__")).cast<std::string>();
}

PyProvider::PyProvider(py::object callable, std::string name)
    : callable_(std::move(callable)), name_(std::move(name)) {}

PyProvider::~PyProvider() {
  py::gil_scoped_acquire gil;
  callable_ = py::object();
  interrupt_.reset();
}

std::optional<py::error_already_set> PyProvider::TakeInterrupt() {
  std::lock_guard lock(mutex_);
  std::optional<py::error_already_set> out = std::move(interrupt_);
  interrupt_.reset();
  return out;
}

Result<llm::ChatResponse> PyProvider::Chat(const std::vector<llm::Message>& messages,
                                           const llm::ChatOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  llm::ChatResponse response;
  {
    py::gil_scoped_acquire gil;
    Json opts = llm::OptionsToJson(options);
    opts["role"] = options.role;
    opts["episode"] = options.episode;
    try {
      py::object reply = callable_(ToPython(llm::ToJson(messages)), ToPython(opts));
      if (!py::isinstance<py::str>(reply)) {
        return MakeError(
            ErrorCode::kRejected,
            fmt::format("model callable {} returned {}, expected str", name_,
                        py::str(py::type::handle_of(reply).attr("__name__")).cast<std::string>()));
      }
      response.text = reply.cast<std::string>();
    } catch (py::error_already_set& e) {
      const std::string line = ExceptionLine(e);
      if (!e.matches(PyExc_Exception)) {
        std::lock_guard lock(mutex_);
        if (!interrupt_) interrupt_.emplace(std::move(e));
      }
      return MakeError(ErrorCode::kUnavailable,
                       fmt::format("model callable {} raised {}", name_, line));
    }
  }
  response.model = name_;
  response.finish_reason = "stop";
  response.latency_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return response;
}

}  // namespace ifl::python
