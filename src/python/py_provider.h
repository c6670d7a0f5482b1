// A Python callable as an llm::Provider: `model(messages, options) -> str`, where messages
// is a list of {"role", "content"[, "images"]} dicts (llm::ToJson) and options a dict of the
// sampling options (temperature, seed, max_tokens, stop; llm::OptionsToJson) plus the
// accounting tags "role" (planner, codegen, constraints, ...) and "episode". The GIL is taken
// for the call only, so episodes in several Python threads interleave.
//
// A callable that raises (or returns something that is not a str) fails the call like any
// provider error: the episode ends with status "llm_error" and the exception's
// "Type: message" line as its reason. A BaseException that is not an Exception
// (KeyboardInterrupt, SystemExit) also ends the call, and is kept for the binding to raise
// again once the episode has returned (TakeInterrupt).
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "llm/provider.h"

namespace ifl::python {

namespace py = pybind11;

class PyProvider final : public llm::Provider {
 public:
  // `name` is what Model() reports and the record shows ("python:<name>").
  PyProvider(py::object callable, std::string name);
  ~PyProvider() override;
  PyProvider(const PyProvider&) = delete;
  PyProvider& operator=(const PyProvider&) = delete;

  Result<llm::ChatResponse> Chat(const std::vector<llm::Message>& messages,
                                 const llm::ChatOptions& options) override;
  std::string Model() const override { return name_; }
  std::string Describe() const override { return "python:" + name_; }

  // The interrupt (KeyboardInterrupt, SystemExit, ...) a call caught, if any. Needs the GIL.
  std::optional<py::error_already_set> TakeInterrupt();

 private:
  py::object callable_;
  std::string name_;
  std::mutex mutex_;  // guards interrupt_
  std::optional<py::error_already_set> interrupt_;
};

// The name a callable is recorded under: its __qualname__ or __name__, else its type's name.
std::string CallableName(py::handle callable);

}  // namespace ifl::python
