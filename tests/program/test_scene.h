// A small Arrange-Blocks scene shaped like the paper's Unstack example (object_4 green under
// object_5 teal under object_6 yellow, a green bowl object_7) for the runtime tests.
#pragma once

#include "domains/program_api.h"
#include "program/python_program.h"
#include "sim/scene.h"

namespace ifl::program::testing {

sim::Scene UnstackScene();
domains::ProgramApi UnstackApi();
// Generous limits: the test machine is shared and loaded.
RuntimeOptions TestOptions();
// A value inside every sampler (midpoint / first value), for grounding once.
ParameterVector MidParams(const ParameterDomain& domain);

}  // namespace ifl::program::testing
