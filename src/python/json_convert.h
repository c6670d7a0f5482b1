// JSON values <-> Python objects: the form every result and record crosses the binding in
// (dicts, lists, str, int, float, bool, None), so Python sees plain data.
#pragma once

#include <pybind11/pybind11.h>

#include <string_view>

#include "core/error.h"
#include "core/json.h"

namespace ifl::python {

namespace py = pybind11;

py::object ToPython(const Json& j);
py::object ToPython(const OrderedJson& j);
// Dicts (str keys), lists, tuples, str, bool, int, float (numpy scalars and arrays through
// their Python values) and None; anything else is an error located at `where` ("plan[0]").
// Needs the GIL.
Result<Json> FromPython(py::handle value, std::string_view where);

}  // namespace ifl::python
