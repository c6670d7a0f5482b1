// The parts of the extension module instructflow._core, one file each: the task catalog and
// scenes (bind_scene.cc), plan checks (bind_check.cc), CCSP (bind_solve.cc), episodes
// (bind_episode.cc), records and results stores (bind_store.cc). The typed results and the
// documented public API are the Python package around it (instructflow/__init__.py).
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "domains/task_instance.h"

namespace ifl::python {

namespace py = pybind11;

// A task instance shared by the Python Scene object and the operations running on it
// (which may outlive the call that started them in another thread).
struct SceneHandle {
  std::shared_ptr<const domains::TaskInstance> instance;
};

void BindScene(py::module_& m);
void BindCheck(py::module_& m);
void BindSolve(py::module_& m);
void BindEpisode(py::module_& m);
void BindStore(py::module_& m);

}  // namespace ifl::python
