// A circular obstacle on the drawing canvas and the nine colour names the generator draws
// from (protocol §4.1), with their RGBA for renderers and the embodied scene.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "domains/drawing/geometry.h"

namespace ifl::drawing {

struct Obstacle {
  std::string name;  // "obstacle_0"
  double x_pos = 0.0;
  double y_pos = 0.0;
  double radius = 0.0;
  std::string color;  // one of kObstacleColors

  Point center() const { return {x_pos, y_pos}; }
  // Python's str(): Obstacle(name="obstacle_0", x_pos=84.44, y_pos=75.8, radius=4.79,
  // color="pink"), numbers as str(round(v, 2)).
  std::string ToString() const;
  bool operator==(const Obstacle&) const = default;
};

struct ObstacleColor {
  std::string_view name;
  std::array<double, 4> rgba;
};

// In the protocol's order (the generator indexes this table).
extern const std::array<ObstacleColor, 9> kObstacleColors;
const ObstacleColor* FindObstacleColor(std::string_view name);

// Python's str(round(v, 2)) for a float: "75.8", "4.0", "84.44", "-0.0".
std::string PythonRound2(double v);

}  // namespace ifl::drawing
