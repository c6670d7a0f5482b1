// The result of a drawing goal check (star, arrow, letter M, enclosing rectangle): pass or
// fail with a reason a person or a model can act on. The geometry of each check is in
// docs/drawing.md.
#pragma once

#include <string>

namespace ifl::drawing {

struct GoalCheck {
  bool passed = false;
  std::string reason;

  static GoalCheck Pass(std::string reason) { return {true, std::move(reason)}; }
  static GoalCheck Fail(std::string reason) { return {false, std::move(reason)}; }
};

// Stroke ends closer than this (canvas units; 6 mm on the table) are joined, and collinear
// pieces within it of each other's line are one stroke.
inline constexpr double kDefaultJoinTolerance = 1.0;

}  // namespace ifl::drawing
