#include "python/json_convert.h"

#include <fmt/core.h>

#include <string>

namespace ifl::python {

namespace {

template <typename J>
py::object Convert(const J& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
    case nlohmann::json::value_t::discarded:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.template get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.template get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.template get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.template get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.template get_ref<const std::string&>());
    case nlohmann::json::value_t::binary:
      return py::bytes(std::string(j.get_binary().begin(), j.get_binary().end()));
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& item : j) out.append(Convert(item));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (auto it = j.begin(); it != j.end(); ++it) out[py::str(it.key())] = Convert(it.value());
      return out;
    }
  }
  return py::none();
}

std::string TypeName(py::handle value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

}  // namespace

py::object ToPython(const Json& j) { return Convert(j); }
py::object ToPython(const OrderedJson& j) { return Convert(j); }

Result<Json> FromPython(py::handle value, std::string_view where) {
  if (value.is_none()) return Json(nullptr);
  if (py::isinstance<py::bool_>(value)) return Json(value.cast<bool>());
  if (py::isinstance<py::int_>(value)) {
    try {
      return Json(value.cast<std::int64_t>());
    } catch (const py::cast_error&) {
      return MakeError(ErrorCode::kInvalidArgument, "integer out of range", std::string(where));
    }
  }
  if (py::isinstance<py::float_>(value)) return Json(value.cast<double>());
  if (py::isinstance<py::str>(value)) return Json(value.cast<std::string>());
  if (py::isinstance<py::dict>(value)) {
    Json out = Json::object();
    for (auto [k, v] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k)) {
        return MakeError(ErrorCode::kInvalidArgument,
                         fmt::format("dict keys must be str, got {}", TypeName(k)),
                         std::string(where));
      }
      const std::string key = k.cast<std::string>();
      IFL_ASSIGN_OR_RETURN(out[key], FromPython(v, fmt::format("{}.{}", where, key)));
    }
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    Json out = Json::array();
    std::size_t i = 0;
    for (py::handle item : value) {
      IFL_ASSIGN_OR_RETURN(Json converted, FromPython(item, fmt::format("{}[{}]", where, i)));
      out.push_back(std::move(converted));
      ++i;
    }
    return out;
  }
  // numpy scalars and arrays (and anything else list-like that knows its Python value).
  if (py::hasattr(value, "tolist")) return FromPython(value.attr("tolist")(), where);
  if (py::hasattr(value, "__index__")) return FromPython(value.attr("__index__")(), where);
  if (py::hasattr(value, "__float__")) return FromPython(value.attr("__float__")(), where);
  return MakeError(ErrorCode::kInvalidArgument,
                   fmt::format("cannot convert a {} to JSON", TypeName(value)), std::string(where));
}

}  // namespace ifl::python
