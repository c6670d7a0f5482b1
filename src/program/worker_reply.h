// The host's reading of the JSON lines the sandbox worker answers `load` and `ground` with
// (docs/program-runtime.md): the "ok" flag, the printed output, the "error" object and the
// parameter domain. Model-written code runs in the worker and can write to its socket
// (tests/data/hostile/forge_response.py), so these read whatever JSON arrives: a field of the
// wrong type reads as missing, and none of them throws.
#pragma once

#include <expected>
#include <string>
#include <string_view>

#include "core/json.h"
#include "program/parameter_domain.h"
#include "program/program_error.h"

namespace ifl::program {

// The "error" object of a failed reply ("kind", "message", "traceback", "line").
ProgramError ErrorFromJson(const Json& j);

// The typed domain from the worker's description (a load reply's "domain"), with the checks
// the host relies on.
std::expected<ParameterDomain, ProgramError> DomainFromJson(const Json& entries);

// Whether the reply says "ok": true (a boolean; anything else is not ok).
bool ReplyOk(const Json& reply);

// The string field `key` of the reply ("" if absent or not a string).
std::string ReplyText(const Json& reply, std::string_view key);

}  // namespace ifl::program
