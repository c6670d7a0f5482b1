// Convex hulls of point sets (Qhull, Debian libqhull-dev's reentrant libqhull_r), and a
// simplification that keeps a hull within a distance tolerance of the original with at most
// a given number of vertices.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/pose.h"

namespace ifl::sim {

struct ConvexHull {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;  // into vertices, outward
  // Facet planes n . x + d = 0 with unit outward normals n: (n, d); inside where all <= 0.
  std::vector<std::array<double, 4>> planes;
  double volume = 0.0;

  // max over planes of n . p + d: <= 0 inside; outside, a lower bound of the distance.
  double SignedDistance(const Vec3& p) const;
};

// Nullopt when the points span no volume (fewer than 4, or coplanar).
std::optional<ConvexHull> ComputeHull(const std::vector<Vec3>& points);

// The hull of a subset of `hull`'s vertices, grown greedily (the vertex farthest outside the
// current subset's hull first) until every vertex is within `tolerance` of it or it has
// `max_vertices`. The result lies inside `hull`.
ConvexHull SimplifyHull(const ConvexHull& hull, int max_vertices, double tolerance);

}  // namespace ifl::sim
