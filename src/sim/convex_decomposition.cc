#include "sim/convex_decomposition.h"

#include <algorithm>
#include <cmath>

#include "sim/convex_hull.h"

namespace ifl::sim {

namespace {

struct Box {
  std::array<int, 3> lo{}, hi{};  // [lo, hi) in cells
};

// The voxel grid of the solid, with a summed-volume table for counts over boxes, and the
// triangles of each (x, y) column for parity tests.
class SolidGrid {
 public:
  SolidGrid(const TriangleMesh& mesh, int resolution) : mesh_(mesh) {
    Vec3 mlo = Vec3::Constant(1e300), mhi = Vec3::Constant(-1e300);
    for (const Vec3& v : mesh.vertices) {
      mlo = mlo.cwiseMin(v);
      mhi = mhi.cwiseMax(v);
    }
    const Vec3 ext = mhi - mlo;
    h_ = std::max(1e-6, ext.maxCoeff() / std::max(4, resolution));
    lo_ = mlo - Vec3::Constant(h_);
    for (int a = 0; a < 3; ++a) n_[a] = static_cast<int>(std::ceil(ext[a] / h_)) + 2;
    columns_.resize(static_cast<std::size_t>(n_[0]) * n_[1]);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
      for (int v : mesh.triangles[t]) {
        x0 = std::min(x0, mesh.vertices[v].x());
        x1 = std::max(x1, mesh.vertices[v].x());
        y0 = std::min(y0, mesh.vertices[v].y());
        y1 = std::max(y1, mesh.vertices[v].y());
      }
      const int i0 = std::max(0, static_cast<int>(std::floor((x0 - lo_.x()) / h_ - 0.5)));
      const int i1 = std::min(n_[0] - 1, static_cast<int>(std::ceil((x1 - lo_.x()) / h_ - 0.5)));
      const int j0 = std::max(0, static_cast<int>(std::floor((y0 - lo_.y()) / h_ - 0.5)));
      const int j1 = std::min(n_[1] - 1, static_cast<int>(std::ceil((y1 - lo_.y()) / h_ - 0.5)));
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) columns_[Column(i, j)].push_back(static_cast<int>(t));
      }
    }
    solid_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], 0);
    for (int j = 0; j < n_[1]; ++j) {
      for (int i = 0; i < n_[0]; ++i) {
        const std::vector<double> zs = Crossings(i, j, Centre(i, j, 0));
        for (int k = 0; k < n_[2]; ++k) {
          const double z = Centre(i, j, k).z();
          const auto below = std::lower_bound(zs.begin(), zs.end(), z) - zs.begin();
          solid_[Index(i, j, k)] = below % 2 == 1;
        }
      }
    }
    const int s0 = n_[0] + 1, s1 = n_[1] + 1;
    sum_.assign(static_cast<std::size_t>(s0) * s1 * (n_[2] + 1), 0);
    const auto s = [&](int i, int j, int k) -> int& {
      return sum_[(static_cast<std::size_t>(k) * s1 + j) * s0 + i];
    };
    for (int k = 0; k < n_[2]; ++k) {
      for (int j = 0; j < n_[1]; ++j) {
        for (int i = 0; i < n_[0]; ++i) {
          s(i + 1, j + 1, k + 1) = solid_[Index(i, j, k)] + s(i, j + 1, k + 1) +
                                   s(i + 1, j, k + 1) + s(i + 1, j + 1, k) - s(i, j, k + 1) -
                                   s(i, j + 1, k) - s(i + 1, j, k) + s(i, j, k);
        }
      }
    }
  }

  double h() const { return h_; }
  const std::array<int, 3>& n() const { return n_; }
  Vec3 Corner(const std::array<int, 3>& c) const { return lo_ + h_ * Vec3(c[0], c[1], c[2]); }
  Vec3 Centre(int i, int j, int k) const { return lo_ + h_ * Vec3(i + 0.5, j + 0.5, k + 0.5); }
  bool Solid(int i, int j, int k) const { return solid_[Index(i, j, k)] != 0; }

  long Count(const Box& b) const {
    const int s0 = n_[0] + 1, s1 = n_[1] + 1;
    const auto s = [&](int i, int j, int k) -> long {
      return sum_[(static_cast<std::size_t>(k) * s1 + j) * s0 + i];
    };
    const auto& l = b.lo;
    const auto& u = b.hi;
    return s(u[0], u[1], u[2]) - s(l[0], u[1], u[2]) - s(u[0], l[1], u[2]) - s(u[0], u[1], l[2]) +
           s(l[0], l[1], u[2]) + s(l[0], u[1], l[2]) + s(u[0], l[1], l[2]) - s(l[0], l[1], l[2]);
  }

  // The cell index of a coordinate along axis `a`, rounded down or up.
  int CellFloor(double x, int a) const { return static_cast<int>(std::floor((x - lo_[a]) / h_)); }
  int CellCeil(double x, int a) const { return static_cast<int>(std::ceil((x - lo_[a]) / h_)); }

  // Whether a point is inside the mesh (ray parity along +z through its column).
  bool Inside(const Vec3& p) const {
    const int i = static_cast<int>(std::floor((p.x() - lo_.x()) / h_));
    const int j = static_cast<int>(std::floor((p.y() - lo_.y()) / h_));
    if (i < 0 || j < 0 || i >= n_[0] || j >= n_[1]) return false;
    const std::vector<double> zs = Crossings(i, j, p);
    return (std::lower_bound(zs.begin(), zs.end(), p.z()) - zs.begin()) % 2 == 1;
  }

  Box All() const { return Box{{0, 0, 0}, n_}; }

 private:
  std::size_t Column(int i, int j) const { return static_cast<std::size_t>(j) * n_[0] + i; }
  std::size_t Index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i;
  }

  // Sorted z of the mesh crossings of the vertical line through p (x, y nudged off edges).
  std::vector<double> Crossings(int i, int j, const Vec3& p) const {
    const double px = p.x() + h_ * 6.180339e-5, py = p.y() + h_ * 4.142135e-5;
    std::vector<double> zs;
    for (int t : columns_[Column(i, j)]) {
      const auto& tri = mesh_.triangles[t];
      const Vec3& a = mesh_.vertices[tri[0]];
      const Vec3& b = mesh_.vertices[tri[1]];
      const Vec3& c = mesh_.vertices[tri[2]];
      const double d = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      if (std::abs(d) < 1e-30) continue;
      const double w1 = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / d;
      const double w2 = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / d;
      const double w3 = 1.0 - w1 - w2;
      if (w1 < 0 || w2 < 0 || w3 < 0) continue;
      zs.push_back(w1 * a.z() + w2 * b.z() + w3 * c.z());
    }
    std::sort(zs.begin(), zs.end());
    return zs;
  }

  const TriangleMesh& mesh_;
  double h_ = 0.0;
  Vec3 lo_ = Vec3::Zero();
  std::array<int, 3> n_{};
  std::vector<std::vector<int>> columns_;
  std::vector<char> solid_;
  std::vector<int> sum_;
};

class Decomposer {
 public:
  Decomposer(const TriangleMesh& mesh, const SolidGrid& grid) : mesh_(mesh), grid_(grid) {
    std::vector<std::pair<int, int>> edges;
    for (const auto& t : mesh.triangles) {
      for (int e = 0; e < 3; ++e) {
        const int a = t[e], b = t[(e + 1) % 3];
        edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    edges_ = std::move(edges);
  }

  // The mesh inside the box: its vertices and the crossings of its edges with the box faces;
  // every `stride`-th vertex only, for scoring cuts (all crossings: they are few, and the cut
  // faces consist of them).
  std::vector<Vec3> Points(const Box& b, int stride) const {
    const Vec3 lo = grid_.Corner(b.lo), hi = grid_.Corner(b.hi);
    constexpr double kEps = 1e-9;
    const auto in = [&](const Vec3& p, int skip) {
      for (int a = 0; a < 3; ++a) {
        if (a != skip && (p[a] < lo[a] - kEps || p[a] > hi[a] + kEps)) return false;
      }
      return true;
    };
    std::vector<Vec3> pts;
    for (std::size_t v = 0; v < mesh_.vertices.size(); v += stride) {
      if (in(mesh_.vertices[v], -1)) pts.push_back(mesh_.vertices[v]);
    }
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      const Vec3& p = mesh_.vertices[edges_[e].first];
      const Vec3& q = mesh_.vertices[edges_[e].second];
      for (int a = 0; a < 3; ++a) {
        for (const double plane : {lo[a], hi[a]}) {
          if ((p[a] - plane) * (q[a] - plane) >= 0) continue;
          const Vec3 x = p + (q - p) * ((plane - p[a]) / (q[a] - p[a]));
          if (in(x, a)) pts.push_back(x);
        }
      }
    }
    return pts;
  }

  // The box shrunk to the cells that hold the mesh inside it (every point of Points(b, 1)), so
  // that no part of the surface is lost however thin. False when nothing is inside.
  bool Shrink(Box& b) const {
    const std::vector<Vec3> pts = Points(b, 1);
    if (pts.size() < 4) return false;
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (const Vec3& p : pts) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = std::max(b.lo[a], grid_.CellFloor(lo[a], a));
      b.hi[a] = std::min(b.hi[a], std::max(b.lo[a] + 1, grid_.CellCeil(hi[a], a)));
    }
    return true;
  }

  double HullVolume(const Box& b, int stride) const {
    const auto hull = ComputeHull(Points(b, stride));
    return hull ? hull->volume : 0.0;
  }

  const std::vector<std::pair<int, int>>& edges() const { return edges_; }

 private:
  const TriangleMesh& mesh_;
  const SolidGrid& grid_;
  std::vector<std::pair<int, int>> edges_;
};

// Distance from a point to the closest point of a triangle (Ericson, Real-Time Collision
// Detection, 5.1.5).
Vec3 ClosestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Distance to the mesh surface: triangles whose bounding sphere is farther than the best so
// far are skipped.
class SurfaceDistance {
 public:
  explicit SurfaceDistance(const TriangleMesh& mesh) : mesh_(mesh) {
    for (const auto& t : mesh.triangles) {
      const Vec3 c = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
      double r = 0;
      for (int v : t) r = std::max(r, (mesh.vertices[v] - c).norm());
      spheres_.emplace_back(c, r);
    }
  }
  double Distance(const Vec3& p) const {
    double best = 1e300;
    for (std::size_t i = 0; i < spheres_.size(); ++i) {
      if ((spheres_[i].first - p).norm() - spheres_[i].second >= best) continue;
      const auto& t = mesh_.triangles[i];
      best = std::min(best, (ClosestOnTriangle(p, mesh_.vertices[t[0]], mesh_.vertices[t[1]],
                                               mesh_.vertices[t[2]]) -
                             p)
                                .norm());
    }
    return best;
  }

 private:
  const TriangleMesh& mesh_;
  std::vector<std::pair<Vec3, double>> spheres_;
};

double MeshVolume(const TriangleMesh& mesh) {
  double volume = 0.0;
  for (const auto& t : mesh.triangles) {
    volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
  }
  return std::abs(volume);
}

}  // namespace

ConvexDecomposition DecomposeConvex(const TriangleMesh& mesh, const DecompositionOptions& options) {
  const SolidGrid grid(mesh, options.grid);
  const Decomposer dec(mesh, grid);
  const double cell = std::pow(grid.h(), 3);
  const double mesh_volume = MeshVolume(mesh);
  const int stride = std::max<int>(1, static_cast<int>(mesh.vertices.size() / 2000));

  struct Part {
    Box box;
    double hull = 0.0, solid = 0.0;
    bool final = false;
    double Concavity() const { return std::max(0.0, hull - solid); }
  };
  std::vector<Part> parts;
  {
    Part p{grid.All()};
    if (dec.Shrink(p.box)) {
      p.hull = dec.HullVolume(p.box, stride);
      p.solid = grid.Count(p.box) * cell;
      parts.push_back(p);
    }
  }
  while (static_cast<int>(parts.size()) < options.max_pieces) {
    double total = 0.0;
    int worst = -1;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      total += parts[i].Concavity();
      if (!parts[i].final && (worst < 0 || parts[i].Concavity() > parts[worst].Concavity())) {
        worst = static_cast<int>(i);
      }
    }
    if (worst < 0 || total <= options.concavity * mesh_volume) break;
    const Part p = parts[worst];
    double best = 0.98 * p.hull;
    Part best_a, best_b;
    bool found = false;
    for (int a = 0; a < 3; ++a) {
      const int len = p.box.hi[a] - p.box.lo[a];
      if (len < 4) continue;
      int last = -1;
      const int steps = std::min(len, 16);
      for (int s = 1; s < steps; ++s) {
        const int cut = p.box.lo[a] + static_cast<int>(std::lround(len * s / double(steps)));
        if (cut == last || cut <= p.box.lo[a] || cut >= p.box.hi[a]) continue;
        last = cut;
        Part pa{p.box}, pb{p.box};
        pa.box.hi[a] = cut;
        pb.box.lo[a] = cut;
        if (!dec.Shrink(pa.box) || !dec.Shrink(pb.box)) continue;
        pa.hull = dec.HullVolume(pa.box, stride);
        pb.hull = dec.HullVolume(pb.box, stride);
        if (pa.hull + pb.hull < best) {
          best = pa.hull + pb.hull;
          best_a = pa;
          best_b = pb;
          found = true;
        }
      }
    }
    if (!found) {
      parts[worst].final = true;
      continue;
    }
    best_a.solid = grid.Count(best_a.box) * cell;
    best_b.solid = grid.Count(best_b.box) * cell;
    parts[worst] = best_a;
    parts.push_back(best_b);
  }

  ConvexDecomposition out;
  std::vector<ConvexHull> hulls;
  for (const Part& p : parts) {
    const auto hull = ComputeHull(dec.Points(p.box, 1));
    if (!hull) continue;
    hulls.push_back(SimplifyHull(*hull, options.max_hull_vertices, options.hull_tolerance));
    out.pieces.push_back(hulls.back().vertices);
  }

  DecompositionFidelity& f = out.fidelity;
  f.mesh_volume = mesh_volume;
  f.pieces = static_cast<int>(hulls.size());
  long in_mesh = 0, in_union = 0, missed = 0, extra = 0;
  const auto& n = grid.n();
  for (int k = 0; k < n[2]; ++k) {
    for (int j = 0; j < n[1]; ++j) {
      for (int i = 0; i < n[0]; ++i) {
        const Vec3 c = grid.Centre(i, j, k);
        bool u = false;
        for (const ConvexHull& h : hulls) u = u || h.SignedDistance(c) <= 0;
        const bool m = grid.Solid(i, j, k);
        in_mesh += m;
        in_union += u;
        missed += m && !u;
        extra += u && !m;
      }
    }
  }
  f.grid_cells = static_cast<int>(in_mesh);
  if (in_mesh > 0) {
    f.volume_ratio = static_cast<double>(in_union) / in_mesh;
    f.missed_fraction = static_cast<double>(missed) / in_mesh;
    f.extra_fraction = static_cast<double>(extra) / in_mesh;
  }
  double sum = 0.0;
  for (const Vec3& v : mesh.vertices) {
    double d = 1e300;
    for (const ConvexHull& h : hulls) d = std::min(d, std::max(0.0, h.SignedDistance(v)));
    if (hulls.empty()) d = 0.0;
    f.uncovered_max = std::max(f.uncovered_max, d);
    sum += d;
  }
  f.uncovered_mean = mesh.vertices.empty() ? 0.0 : sum / mesh.vertices.size();
  sum = 0.0;
  int outside = 0;
  const SurfaceDistance surface(mesh);
  for (const ConvexHull& h : hulls) {
    for (const auto& t : h.triangles) {
      const Vec3 c = (h.vertices[t[0]] + h.vertices[t[1]] + h.vertices[t[2]]) / 3.0;
      if (grid.Inside(c)) continue;
      const double d = surface.Distance(c);
      f.overfill_max = std::max(f.overfill_max, d);
      sum += d;
      ++outside;
    }
  }
  f.overfill_mean = outside > 0 ? sum / outside : 0.0;
  return out;
}

Json ToJson(const DecompositionFidelity& f) {
  return Json{{"mesh_volume", f.mesh_volume},
              {"volume_ratio", f.volume_ratio},
              {"missed_fraction", f.missed_fraction},
              {"extra_fraction", f.extra_fraction},
              {"uncovered_max", f.uncovered_max},
              {"uncovered_mean", f.uncovered_mean},
              {"overfill_max", f.overfill_max},
              {"overfill_mean", f.overfill_mean},
              {"pieces", f.pieces},
              {"grid_cells", f.grid_cells}};
}

DecompositionFidelity FidelityFromJson(const Json& j) {
  DecompositionFidelity f;
  f.mesh_volume = j.value("mesh_volume", 0.0);
  f.volume_ratio = j.value("volume_ratio", 0.0);
  f.missed_fraction = j.value("missed_fraction", 0.0);
  f.extra_fraction = j.value("extra_fraction", 0.0);
  f.uncovered_max = j.value("uncovered_max", 0.0);
  f.uncovered_mean = j.value("uncovered_mean", 0.0);
  f.overfill_max = j.value("overfill_max", 0.0);
  f.overfill_mean = j.value("overfill_mean", 0.0);
  f.pieces = j.value("pieces", 0);
  f.grid_cells = j.value("grid_cells", 0);
  return f;
}

}  // namespace ifl::sim
