// The drawing as a graph, for the goal checks: strokes (drawn lines with collinear pieces
// merged) are edges, junctions (stroke ends joined within a tolerance) are nodes. Orders a
// set of strokes into a simple path or cycle when it is one.
#pragma once

#include <optional>
#include <vector>

#include "domains/drawing/geometry.h"

namespace ifl::drawing {

// A simple path (junctions.size() == strokes.size() + 1) or cycle (equal sizes; stroke i
// joins junction i and i + 1 mod n), in walking order.
struct Chain {
  std::vector<int> junctions;
  std::vector<int> strokes;
};

class StrokeGraph {
 public:
  // Merges collinear pieces of `lines` and joins stroke ends closer than `join_tolerance`.
  StrokeGraph(const std::vector<Segment>& lines, double join_tolerance);

  const std::vector<Segment>& strokes() const { return strokes_; }
  int num_strokes() const { return static_cast<int>(strokes_.size()); }
  int num_junctions() const { return static_cast<int>(junctions_.junctions.size()); }
  // Junction of end `end` (0 = a, 1 = b) of stroke `stroke`.
  int JunctionOf(int stroke, int end) const;
  Point Position(int junction) const;
  // Number of stroke ends at the junction.
  int Degree(int junction) const;
  // Whether a stroke starts and ends at the same junction (shorter than the tolerance).
  bool IsLoop(int stroke) const { return JunctionOf(stroke, 0) == JunctionOf(stroke, 1); }
  // Groups of strokes connected through junctions, each sorted, ordered by first stroke.
  std::vector<std::vector<int>> Components() const;
  // The strokes as one simple cycle (closed) or one simple path (open), or nullopt.
  std::optional<Chain> Order(const std::vector<int>& strokes, bool closed) const;

 private:
  std::vector<Segment> strokes_;
  Junctions junctions_;
};

}  // namespace ifl::drawing
