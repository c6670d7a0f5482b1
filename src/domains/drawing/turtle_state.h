// The state of the Draw domain (protocol §4.1): the obstacles and the lines drawn so far.
// Its text form is what the model sees (only the obstacles, as PRoC3S prints it); its JSON
// form is the scene file format, loadable with located errors.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "domains/drawing/geometry.h"
#include "domains/drawing/obstacle.h"

namespace ifl::drawing {

// A drawn line, with the field names of the protocol's Line / DrawnLine.
struct DrawnLine {
  double p1_x = 0.0;
  double p1_y = 0.0;
  double p2_x = 0.0;
  double p2_y = 0.0;

  Segment segment() const { return {{p1_x, p1_y}, {p2_x, p2_y}}; }
  bool operator==(const DrawnLine&) const = default;
};

struct TurtleState {
  std::vector<Obstacle> obstacles;
  std::vector<DrawnLine> drawn_lines;

  const Obstacle* Find(std::string_view name) const;
  // The obstacle with the largest radius (the first of equals); null when there are none.
  const Obstacle* Largest() const;
  std::vector<Segment> Segments() const;

  // TurtleState(obstacles=[Obstacle(...), Obstacle(...)]) — the obstacles only, joined by ", ".
  std::string ToString() const;
  bool operator==(const TurtleState&) const = default;
};

// {"domain": "drawing", "obstacles": [{"name", "x_pos", "y_pos", "radius", "color"}, ...],
//  "drawn_lines": [[x1, y1, x2, y2], ...]}
Json ToJson(const TurtleState& state);
// Rejects (with the JSON path of the offending value, prefixed by `where`) a missing or
// mistyped field, non-finite numbers, a non-positive radius, an unknown colour, an empty or
// duplicate name and a drawn line without exactly 4 numbers. "domain" and "drawn_lines" are
// optional. It does not require the generator's layout rules (inside, disjoint), so hand-made
// scenes for tests and studies load as written.
Result<TurtleState> TurtleStateFromJson(const Json& j, std::string_view where);
// Reads a scene file: syntax errors are located as "<path>:<line>:<column>", content errors by
// the JSON path after the file name.
Result<TurtleState> LoadTurtleState(const std::filesystem::path& path);

}  // namespace ifl::drawing
