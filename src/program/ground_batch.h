// The host's side of a `ground` batch in the flat layout (worker/flat_batch.h): the calls'
// indices, seeds and parameters encoded for the worker, and the worker's answer decoded
// straight into plans and program errors. Anything in an answer that departs from the layout
// (a wrong count, a bound, an unknown tag, a non-finite number, trailing bytes) makes the whole
// answer malformed: the caller treats that as a protocol breach of the worker.
#pragma once

#include <cstddef>
#include <cstdint>
#include <expected>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/action.h"
#include "program/parameter_domain.h"
#include "program/program_error.h"
#include "program/worker/flat_batch.h"

namespace ifl::program {

// Appends the request for calls `indices` (into `params` and `seeds`; every vector has
// `arity` values) to `out`.
void EncodeGroundRequest(std::span<const std::size_t> indices,
                         const std::vector<ParameterVector>& params,
                         const std::vector<std::uint64_t>& seeds, std::size_t arity,
                         flat::Writer& out);

// The answers to `count` calls, in order, or why `payload` is malformed. A failed call's
// printed output is appended to its traceback ("The program printed: ...").
std::expected<std::vector<std::expected<Plan, ProgramError>>, std::string> DecodeGroundResponse(
    std::string_view payload, std::size_t count);

}  // namespace ifl::program
