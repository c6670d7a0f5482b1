#include "sim/convex_hull.h"

#include <algorithm>
#include <cstdio>
#include <functional>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace ifl::sim {

double ConvexHull::SignedDistance(const Vec3& p) const {
  double d = -1e300;
  for (const auto& pl : planes)
    d = std::max(d, pl[0] * p.x() + pl[1] * p.y() + pl[2] * p.z() + pl[3]);
  return d;
}

namespace {

// Qhull reports input errors (e.g. a flat point set) on its error stream: keep them quiet.
FILE* QuietStream() {
  static FILE* null = std::fopen("/dev/null", "w");
  return null;
}

}  // namespace

std::optional<ConvexHull> ComputeHull(const std::vector<Vec3>& points) {
  if (points.size() < 4) return std::nullopt;
  std::vector<coordT> coords;
  coords.reserve(3 * points.size());
  for (const Vec3& p : points) {
    coords.push_back(p.x());
    coords.push_back(p.y());
    coords.push_back(p.z());
  }
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, QuietStream());
  char flags[] = "qhull Qt";
  const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, flags,
                                nullptr, QuietStream());
  std::optional<ConvexHull> out;
  if (code == 0) {
    qh_getarea(qh, qh->facet_list);
    ConvexHull h;
    h.volume = qh->totvol;
    std::vector<int> index(points.size(), -1);
    vertexT* vertex;
    FORALLvertices {
      const int id = qh_pointid(qh, vertex->point);
      index[id] = static_cast<int>(h.vertices.size());
      h.vertices.push_back(points[id]);
    }
    facetT* facet;
    FORALLfacets {
      h.planes.push_back({facet->normal[0], facet->normal[1], facet->normal[2], facet->offset});
      std::array<int, 3> tri{};
      int k = 0;
      vertexT** vertexp;
      FOREACHvertex_(facet->vertices) {
        if (k < 3) tri[k] = index[qh_pointid(qh, vertex->point)];
        ++k;
      }
      if (k == 3) {
        // Qhull's vertex order is not oriented: make the triangle face along the normal.
        const Vec3 n(facet->normal[0], facet->normal[1], facet->normal[2]);
        const Vec3& a = h.vertices[tri[0]];
        if ((h.vertices[tri[1]] - a).cross(h.vertices[tri[2]] - a).dot(n) < 0) {
          std::swap(tri[1], tri[2]);
        }
        h.triangles.push_back(tri);
      }
    }
    if (h.volume > 0) out = std::move(h);
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return out;
}

ConvexHull SimplifyHull(const ConvexHull& hull, int max_vertices, double tolerance) {
  const int n = static_cast<int>(hull.vertices.size());
  if (n <= max_vertices) return hull;
  std::vector<char> chosen(n, 0);
  std::vector<Vec3> subset;
  const auto take = [&](int i) {
    if (!chosen[i]) {
      chosen[i] = 1;
      subset.push_back(hull.vertices[i]);
    }
  };
  // Start from the extreme vertices along the axes and the diagonals.
  const Vec3 dirs[] = {Vec3::UnitX(),  Vec3::UnitY(),  Vec3::UnitZ(), Vec3(1, 1, 1),
                       Vec3(1, -1, 1), Vec3(-1, 1, 1), Vec3(1, 1, -1)};
  for (const Vec3& d : dirs) {
    int lo = 0, hi = 0;
    for (int i = 1; i < n; ++i) {
      if (hull.vertices[i].dot(d) < hull.vertices[lo].dot(d)) lo = i;
      if (hull.vertices[i].dot(d) > hull.vertices[hi].dot(d)) hi = i;
    }
    take(lo);
    take(hi);
  }
  // Each round adds up to 8 of the farthest vertices outside, at least max(5 mm, 20 x the
  // tolerance) apart from each other, so that a round fixes several regions at once.
  std::optional<ConvexHull> current = ComputeHull(subset);
  std::vector<std::pair<double, int>> outside;
  while (static_cast<int>(subset.size()) < max_vertices) {
    if (!current) return hull;
    outside.clear();
    for (int i = 0; i < n; ++i) {
      if (chosen[i]) continue;
      const double d = current->SignedDistance(hull.vertices[i]);
      if (d > tolerance) outside.emplace_back(d, i);
    }
    if (outside.empty()) break;
    std::sort(outside.begin(), outside.end(), std::greater<>());
    const double spacing = std::max(0.005, 20 * tolerance);
    std::vector<int> batch;
    for (const auto& [d, i] : outside) {
      if (static_cast<int>(subset.size() + batch.size()) >= max_vertices || batch.size() >= 8)
        break;
      bool far = true;
      for (int j : batch) far = far && (hull.vertices[j] - hull.vertices[i]).norm() > spacing;
      if (far) batch.push_back(i);
    }
    for (int i : batch) take(i);
    current = ComputeHull(subset);
  }
  return current ? *current : hull;
}

}  // namespace ifl::sim
