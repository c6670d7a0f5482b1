// The sandbox runtime the Python API starts: model-written code runs only in
// instructflow-worker processes, exactly as for the CLI. The worker is $IFL_WORKER when set,
// else the instructflow-worker beside the extension module (the package directory: the build
// copies it there, and `pip install` packages it), else program::FindWorkerExecutable()'s
// build-configured path.
#pragma once

#include <filesystem>

#include "program/python_program.h"

namespace ifl::python {

// The worker beside the loaded extension module, or empty when there is none (or IFL_WORKER
// is set, which FindWorkerExecutable() then honours).
std::filesystem::path PackagedWorker();

program::RuntimeOptions PythonRuntimeOptions();

}  // namespace ifl::python
