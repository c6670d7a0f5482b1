#include "domains/drawing/program_api.h"

#include <string>

namespace ifl::drawing {

domains::ProgramApi MakeProgramApi(const TurtleState& state) {
  std::string source(domains::ProgramApiPrelude());
  source += "\n\n";
  source += ProgramApiSource();
  return domains::ProgramApi{"drawing", std::move(source), ToJson(state)};
}

}  // namespace ifl::drawing
