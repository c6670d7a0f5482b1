#include "domains/drawing/obstacle.h"

#include <fmt/format.h>

#include <cstdio>

namespace ifl::drawing {

namespace {
constexpr std::array<double, 4> Rgb(int r, int g, int b) {
  return {r / 255.0, g / 255.0, b / 255.0, 1.0};
}
}  // namespace

const std::array<ObstacleColor, 9> kObstacleColors = {{
    {"blue", Rgb(78, 121, 167)},
    {"red", Rgb(255, 87, 89)},
    {"green", Rgb(89, 169, 79)},
    {"yellow", Rgb(237, 201, 72)},
    {"orange", Rgb(251, 106, 74)},
    {"purple", Rgb(123, 102, 210)},
    {"pink", Rgb(247, 104, 161)},
    {"teal", Rgb(68, 170, 153)},
    {"brown", Rgb(166, 86, 40)},
}};

const ObstacleColor* FindObstacleColor(std::string_view name) {
  for (const ObstacleColor& c : kObstacleColors) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

std::string PythonRound2(double v) {
  // round(v, 2) is the correctly rounded 2-decimal value (glibc's printf rounds exactly, ties
  // to even, as CPython's round does); repr() of that float drops trailing zeros but keeps one
  // decimal, which for 2-decimal values below 1e15 is the same as trimming the fixed form
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s(buf);
  if (s.find_first_of("ni") != std::string::npos) return s;  // nan, inf
  while (s.back() == '0' && s[s.size() - 2] != '.') s.pop_back();
  return s;
}

std::string Obstacle::ToString() const {
  return fmt::format("Obstacle(name=\"{}\", x_pos={}, y_pos={}, radius={}, color=\"{}\")", name,
                     PythonRound2(x_pos), PythonRound2(y_pos), PythonRound2(radius), color);
}

}  // namespace ifl::drawing
