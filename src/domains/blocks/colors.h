// The colour table of the Arrange-Blocks protocol (§2.1): names and RGBA (value/255, alpha 1).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scene.h"

namespace ifl::blocks {

// RGBA of a protocol colour name, or nullopt for an unknown name.
std::optional<sim::Rgba> ColorRgba(std::string_view name);

// Every colour name, in the protocol's table order.
const std::vector<std::string>& ColorNames();

}  // namespace ifl::blocks
