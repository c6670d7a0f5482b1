// instructflow._core: the compiled half of the Python API (docs/python.md). The public,
// documented functions and the typed results are in the package's __init__.py.
#include <pybind11/pybind11.h>

#include "python/bindings.h"
#include "python/errors.h"
#include "python/runtime_options.h"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "The compiled core of the instructflow Python API; use the instructflow package.";
  ifl::python::RegisterErrors(m);
  ifl::python::BindScene(m);
  ifl::python::BindCheck(m);
  ifl::python::BindSolve(m);
  ifl::python::BindEpisode(m);
  ifl::python::BindStore(m);
  m.def(
      "packaged_worker", [] { return ifl::python::PackagedWorker().string(); },
      "The instructflow-worker beside this module ('' when IFL_WORKER is set or there is none).");
}
