#include "domains/ycb/ycb_simulator.h"

namespace ifl::ycb {

YcbSimulator::YcbSimulator(std::shared_ptr<const sim::TwinModel> model)
    : twin_(model), sampler_(model) {
  twin_.Reset();
}

}  // namespace ifl::ycb
