#include "ycb_standin_meshes.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <numbers>

#include "core/check.h"
#include "sim/ycb_objects.h"

namespace ifl::ycb_standin {

namespace {

using sim::TriangleMesh;
constexpr double kPi = std::numbers::pi;

// Vertex `ring * per + k` of a grid of rings.
void RingQuads(TriangleMesh& m, int first, int rings, int per, bool closed) {
  const int segs = closed ? per : per - 1;
  for (int r = 0; r + 1 < rings; ++r) {
    for (int k = 0; k < segs; ++k) {
      const int a = first + r * per + k, b = first + r * per + (k + 1) % per;
      const int c = a + per, d = b + per;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  }
}

// A fan closing ring `ring` (of `per` vertices starting at `first`) to a new centre vertex.
void Cap(TriangleMesh& m, int first, int per, bool flip) {
  Vec3 c = Vec3::Zero();
  for (int k = 0; k < per; ++k) c += m.vertices[first + k];
  const int centre = static_cast<int>(m.vertices.size());
  m.vertices.push_back(c / per);
  for (int k = 0; k < per; ++k) {
    const int a = first + k, b = first + (k + 1) % per;
    m.triangles.push_back(flip ? std::array<int, 3>{centre, b, a}
                               : std::array<int, 3>{centre, a, b});
  }
}

// A bar swept along a horizontal path: elliptic sections of half width a(t) and half height
// b(t) centred b(t) above the table, flattened below `flat` (the side the scan rested on).
TriangleMesh Sweep(const std::function<Vec3(double)>& path, const std::function<double(double)>& a,
                   const std::function<double(double)>& b, double flat) {
  constexpr int kRings = 161, kPer = 100;
  TriangleMesh m;
  for (int r = 0; r < kRings; ++r) {
    const double t = static_cast<double>(r) / (kRings - 1);
    const Vec3 p = path(t);
    const Vec3 tangent =
        (path(std::min(1.0, t + 1e-4)) - path(std::max(0.0, t - 1e-4))).normalized();
    const Vec3 n(-tangent.y(), tangent.x(), 0.0);
    for (int k = 0; k < kPer; ++k) {
      const double th = 2 * kPi * k / kPer;
      Vec3 v = p + n * (a(t) * std::cos(th));
      v.z() = std::max(flat, b(t) + b(t) * std::sin(th));
      m.vertices.push_back(v);
    }
  }
  RingQuads(m, 0, kRings, kPer, true);
  Cap(m, 0, kPer, false);
  Cap(m, (kRings - 1) * kPer, kPer, true);
  return m;
}

// A body of revolution about z with radius r(z / height), flat where r(0) > 0.
TriangleMesh Revolve(double height, const std::function<double(double)>& r) {
  constexpr int kRings = 121, kPer = 128;
  TriangleMesh m;
  for (int i = 0; i < kRings; ++i) {
    const double u = static_cast<double>(i) / (kRings - 1);
    for (int k = 0; k < kPer; ++k) {
      const double th = 2 * kPi * k / kPer;
      m.vertices.emplace_back(r(u) * std::cos(th), r(u) * std::sin(th), u * height);
    }
  }
  RingQuads(m, 0, kRings, kPer, true);
  Cap(m, 0, kPer, true);
  Cap(m, (kRings - 1) * kPer, kPer, false);
  return m;
}

// A prism: the counter-clockwise outline extruded to `height`, its walls cut into ~1000
// columns and 16 rows (≈ 32k triangles); the
// caps are the given rectangles (x0, y0, x1, y1) tiling the outline, or a fan when none.
TriangleMesh Extrude(const std::vector<Vec3>& outline, double height,
                     const std::vector<std::array<double, 4>>& rects) {
  double perimeter = 0.0;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    perimeter += (outline[(i + 1) % outline.size()] - outline[i]).norm();
  }
  std::vector<Vec3> ring;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec3& p = outline[i];
    const Vec3& q = outline[(i + 1) % outline.size()];
    const int n = std::max(1, static_cast<int>(std::ceil((q - p).norm() / (perimeter / 1000))));
    for (int k = 0; k < n; ++k) ring.push_back(p + (q - p) * (static_cast<double>(k) / n));
  }
  constexpr int kLevels = 17;
  TriangleMesh m;
  const int per = static_cast<int>(ring.size());
  for (int l = 0; l < kLevels; ++l) {
    for (const Vec3& p : ring) m.vertices.emplace_back(p.x(), p.y(), height * l / (kLevels - 1));
  }
  RingQuads(m, 0, kLevels, per, true);
  if (rects.empty()) {
    Cap(m, 0, per, true);
    Cap(m, (kLevels - 1) * per, per, false);
    return m;
  }
  for (const auto& rc : rects) {
    for (const double z : {0.0, height}) {
      const int b = static_cast<int>(m.vertices.size());
      m.vertices.emplace_back(rc[0], rc[1], z);
      m.vertices.emplace_back(rc[2], rc[1], z);
      m.vertices.emplace_back(rc[2], rc[3], z);
      m.vertices.emplace_back(rc[0], rc[3], z);
      if (z == 0.0) {
        m.triangles.push_back({b, b + 2, b + 1});
        m.triangles.push_back({b, b + 3, b + 2});
      } else {
        m.triangles.push_back({b, b + 1, b + 2});
        m.triangles.push_back({b, b + 2, b + 3});
      }
    }
  }
  return m;
}

double Bump(double t, double centre, double half) {
  const double s = (t - centre) / half;
  return s * s >= 1 ? 0.0 : std::sqrt(1 - s * s);
}

TriangleMesh Shape(sim::ObjectKind kind) {
  using K = sim::ObjectKind;
  switch (kind) {
    case K::kBanana: {  // a bar bent through ~160 degrees of a circle, tapering to its ends
      const double rho = 0.086, span = 2.8;
      const auto taper = [](double t) { return 0.35 + 0.65 * std::sqrt(std::sin(kPi * t)); };
      return Sweep(
          [&](double t) {
            const double ang = -span / 2 + span * t;
            return Vec3(rho * (1 - std::cos(ang)), rho * std::sin(ang), 0.0);
          },
          [&](double t) { return 0.018 * taper(t); }, [&](double t) { return 0.0185 * taper(t); },
          0.003);
    }
    case K::kStrawberry:
      return Revolve(0.046, [](double u) {
        return 0.0225 * std::pow(std::sin(kPi * (0.12 + 0.88 * u)), 0.7) * (1.1 - 0.35 * u);
      });
    case K::kApple:
      return Revolve(0.072, [](double u) {
        return 0.0375 * std::pow(std::sin(kPi * (0.08 + 0.86 * u)), 0.45);
      });
    case K::kPear: {  // lying along y: body, waist, neck
      const auto r = [](double t) {
        return std::max({0.002, 0.033 * Bump(t, 0.34, 0.36), 0.021 * Bump(t, 0.8, 0.2)});
      };
      return Sweep([](double t) { return Vec3(0.0, 0.1 * t, 0.0); }, r, r, 0.003);
    }
    case K::kPottedMeatCan: {  // a rounded rectangle, upright
      std::vector<Vec3> outline;
      const double hx = 0.051, hy = 0.030, rc = 0.01;
      const double cx[4] = {hx - rc, -hx + rc, -hx + rc, hx - rc};
      const double cy[4] = {hy - rc, hy - rc, -hy + rc, -hy + rc};
      for (int c = 0; c < 4; ++c) {
        for (int k = 0; k <= 8; ++k) {
          const double th = kPi / 2 * (c + k / 8.0);
          outline.emplace_back(cx[c] + rc * std::cos(th), cy[c] + rc * std::sin(th), 0.0);
        }
      }
      return Extrude(outline, 0.084, {});
    }
    case K::kPowerDrill: {  // lying flat: barrel along x, handle along -y, battery at its end
      const std::vector<Vec3> outline = {{-0.092, 0.025, 0}, {-0.005, 0.025, 0}, {-0.005, -0.07, 0},
                                         {-0.03, -0.07, 0},  {-0.03, -0.103, 0}, {0.07, -0.103, 0},
                                         {0.07, -0.07, 0},   {0.04, -0.07, 0},   {0.04, 0.025, 0},
                                         {0.092, 0.025, 0},  {0.092, 0.08, 0},   {-0.092, 0.08, 0}};
      return Extrude(outline, 0.057,
                     {{-0.092, 0.025, 0.092, 0.08},
                      {-0.005, -0.07, 0.04, 0.025},
                      {-0.03, -0.103, 0.07, -0.07}});
    }
    default:
      break;
  }
  IFL_CHECK(false, "not a YCB kind: {}", sim::ObjectKindName(kind));
  return {};
}

}  // namespace

TriangleMesh StandInMesh(sim::ObjectKind kind) {
  TriangleMesh m = Shape(kind);
  // Scaled onto the real mesh's bounds, placed off the origin as the scans are.
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (const Vec3& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const sim::YcbObjectInfo& info = sim::YcbInfo(kind);
  const Vec3 target_lo = info.bounds_min + Vec3(0.012, -0.021, 0.0);
  for (Vec3& v : m.vertices) {
    v = target_lo + (v - lo).cwiseProduct(info.extents).cwiseQuotient(hi - lo);
  }
  return m;
}

Status WritePly(const sim::TriangleMesh& mesh, const std::filesystem::path& file) {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  const std::filesystem::path tmp = file.string() + fmt::format(".tmp{}", ::getpid());
  std::ofstream out(tmp, std::ios::binary);
  if (!out) return MakeError(ErrorCode::kIo, "cannot write the mesh", file.string());
  out << "ply\nformat binary_little_endian 1.0\ncomment instructflow YCB stand-in\n"
      << "element vertex " << mesh.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\n"
      << "property float ny\nproperty float nz\nelement face " << mesh.triangles.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& p : mesh.vertices) {
    const float v[6] = {static_cast<float>(p.x()),
                        static_cast<float>(p.y()),
                        static_cast<float>(p.z()),
                        0.0F,
                        0.0F,
                        0.0F};
    out.write(reinterpret_cast<const char*>(v), sizeof v);
  }
  for (const auto& t : mesh.triangles) {
    out.put(3);
    const std::int32_t idx[3] = {t[0], t[1], t[2]};
    out.write(reinterpret_cast<const char*>(idx), sizeof idx);
  }
  out.close();
  if (!out) return MakeError(ErrorCode::kIo, "cannot write the mesh", file.string());
  std::filesystem::rename(tmp, file, ec);
  if (ec) return MakeError(ErrorCode::kIo, "cannot write the mesh: " + ec.message(), file.string());
  return {};
}

Status WriteStandInDataset(const std::filesystem::path& dir) {
  for (const sim::ObjectKind kind : sim::YcbKinds()) {
    IFL_TRY(WritePly(StandInMesh(kind), dir / std::string(sim::YcbInfo(kind).folder) /
                                            "google_16k" / "nontextured.ply"));
  }
  return {};
}

const std::string& StandInDatasetDir() {
  static const std::string dir = [] {
    const auto root = std::filesystem::temp_directory_path();
    const auto d = root / "ifl_ycb_standins_v1";
    const Status written = WriteStandInDataset(d);
    IFL_CHECK(written.has_value(), "{}", written.error().ToString());
    ::setenv("IFL_YCB_PIECE_CACHE", (root / "ifl_ycb_standin_pieces").c_str(), 1);
    return d.string();
  }();
  return dir;
}

std::vector<std::string> MeshDatasetsForTests() {
  std::vector<std::string> dirs{StandInDatasetDir()};
  if (const char* real = std::getenv("IFL_YCB_DIR"); real && *real) dirs.emplace_back(real);
  return dirs;
}

}  // namespace ifl::ycb_standin
