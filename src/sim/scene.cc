#include "sim/scene.h"

#include <array>
#include <utility>

namespace ifl::sim {

namespace {

constexpr std::array<std::pair<ObjectKind, std::string_view>, 8> kKindNames = {{
    {ObjectKind::kBlock, "block"},
    {ObjectKind::kBowl, "bowl"},
    {ObjectKind::kBanana, "banana"},
    {ObjectKind::kStrawberry, "strawberry"},
    {ObjectKind::kPottedMeatCan, "potted_meat_can"},
    {ObjectKind::kApple, "apple"},
    {ObjectKind::kPear, "pear"},
    {ObjectKind::kPowerDrill, "power_drill"},
}};

}  // namespace

std::string_view ObjectKindName(ObjectKind kind) {
  for (const auto& [k, n] : kKindNames) {
    if (k == kind) return n;
  }
  return "unknown";
}

std::optional<ObjectKind> ObjectKindFromName(std::string_view name) {
  for (const auto& [k, n] : kKindNames) {
    if (n == name) return k;
  }
  return std::nullopt;
}

}  // namespace ifl::sim
