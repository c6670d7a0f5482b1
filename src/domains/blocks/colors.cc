#include "domains/blocks/colors.h"

#include <array>

namespace ifl::blocks {

namespace {

struct NamedColor {
  std::string_view name;
  int r, g, b;
};

constexpr std::array<NamedColor, 9> kColors = {{
    {"blue", 78, 121, 167},
    {"red", 255, 87, 89},
    {"green", 89, 169, 79},
    {"yellow", 237, 201, 72},
    {"orange", 251, 106, 74},
    {"purple", 123, 102, 210},
    {"pink", 247, 104, 161},
    {"teal", 68, 170, 153},
    {"brown", 166, 86, 40},
}};

}  // namespace

std::optional<sim::Rgba> ColorRgba(std::string_view name) {
  for (const NamedColor& c : kColors) {
    if (c.name == name) return sim::Rgba{c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0};
  }
  return std::nullopt;
}

const std::vector<std::string>& ColorNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const NamedColor& c : kColors) out.emplace_back(c.name);
    return out;
  }();
  return names;
}

}  // namespace ifl::blocks
