#include "sim/ycb_shapes.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "core/check.h"
#include "core/sha256.h"
#include "sim/ply_mesh.h"

namespace ifl::sim {

namespace {

// Bumped whenever the decomposition's method or options change, so old cache files are not
// used.
constexpr int kPieceCacheVersion = 1;

Json VecJson(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

std::optional<Vec3> JsonVec(const Json& j) {
  if (!j.is_array() || j.size() != 3) return std::nullopt;
  for (const Json& x : j) {
    if (!x.is_number()) return std::nullopt;
  }
  Vec3 v(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
  if (!v.allFinite()) return std::nullopt;
  return v;
}

void SetBounds(YcbShape& s, const Vec3& lo, const Vec3& hi) {
  s.bounds_min = lo;
  s.bounds_max = hi;
  s.extents = hi - lo;
  s.com_height = -lo.z();
}

Json ShapeToCache(const YcbShape& s) {
  Json pieces = Json::array();
  for (const auto& hull : s.hulls) {
    Json h = Json::array();
    for (const Vec3& v : hull) h.push_back(VecJson(v));
    pieces.push_back(std::move(h));
  }
  return Json{{"version", kPieceCacheVersion},       {"sha256", s.sha256},
              {"bounds_min", VecJson(s.bounds_min)}, {"bounds_max", VecJson(s.bounds_max)},
              {"pieces", std::move(pieces)},         {"fidelity", ToJson(s.fidelity)}};
}

// A cached shape, or nullopt when the file is absent, stale or damaged (then it is rebuilt).
std::optional<YcbShape> ShapeFromCache(const std::filesystem::path& path, const std::string& sha) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  const Json j = Json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || j.value("version", 0) != kPieceCacheVersion ||
      j.value("sha256", std::string()) != sha || !j.contains("pieces") || !j["pieces"].is_array()) {
    return std::nullopt;
  }
  const auto lo = JsonVec(j.value("bounds_min", Json())),
             hi = JsonVec(j.value("bounds_max", Json()));
  if (!lo || !hi) return std::nullopt;
  YcbShape s;
  SetBounds(s, *lo, *hi);
  for (const Json& piece : j["pieces"]) {
    if (!piece.is_array() || piece.size() < 4) return std::nullopt;
    std::vector<Vec3> hull;
    for (const Json& v : piece) {
      const auto p = JsonVec(v);
      if (!p) return std::nullopt;
      hull.push_back(*p);
    }
    s.hulls.push_back(std::move(hull));
  }
  if (s.hulls.empty()) return std::nullopt;
  if (j.contains("fidelity") && j["fidelity"].is_object())
    s.fidelity = FidelityFromJson(j["fidelity"]);
  s.from_cache = true;
  return s;
}

// Written to a temporary name and renamed, so a reader never sees half a file. A cache that
// cannot be written is not an error: the pieces are recomputed next time.
void WriteCache(const std::filesystem::path& path, const YcbShape& s) {
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  const std::filesystem::path tmp = path.string() + fmt::format(".tmp{}", ::getpid());
  {
    std::ofstream out(tmp);
    if (!out) return;
    out << ShapeToCache(s).dump();
    if (!out) return;
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) std::filesystem::remove(tmp, ec);
}

Result<YcbShape> ShapeFromMesh(const std::filesystem::path& file) {
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    if (!in) return MakeError(ErrorCode::kNotFound, "cannot open the mesh file", file.string());
    std::ostringstream ss;
    ss << in.rdbuf();
    bytes = ss.str();
  }
  const std::string sha = Sha256Hex(bytes);
  const std::filesystem::path cache =
      YcbPieceCacheDir() / fmt::format("{}-v{}.json", sha, kPieceCacheVersion);
  if (auto cached = ShapeFromCache(cache, sha)) {
    cached->sha256 = sha;
    return *cached;
  }
  IFL_ASSIGN_OR_RETURN(TriangleMesh mesh, ReadPly(file));
  const Vec3 centroid = VolumeCentroid(mesh);
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (Vec3& v : mesh.vertices) {
    v -= centroid;
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  YcbShape s;
  SetBounds(s, lo, hi);
  s.sha256 = sha;
  ConvexDecomposition d = DecomposeConvex(mesh);
  if (d.pieces.empty() || d.fidelity.mesh_volume <= 0) {
    return MakeError(ErrorCode::kInvalidArgument, "the mesh encloses no volume", file.string());
  }
  s.hulls = std::move(d.pieces);
  s.fidelity = d.fidelity;
  WriteCache(cache, s);
  return s;
}

}  // namespace

std::vector<std::pair<Vec3, Vec3>> YcbShape::PieceBoxes(const Pose& pose) const {
  std::vector<std::pair<Vec3, Vec3>> out;
  const Mat3 rot = pose.Rotation();
  for (const auto& hull : hulls) {
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (const Vec3& v : hull) {
      const Vec3 w = pose.position + rot * v;
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
    out.emplace_back(lo, hi);
  }
  for (const YcbPiece& p : primitives) {
    const Vec3 c = pose * p.position;
    Vec3 half;
    if (p.shape == YcbPiece::Shape::kSphere) {
      half = Vec3::Constant(p.half_extents.x());
    } else {
      const Mat3 r = rot * Eigen::AngleAxisd(p.yaw, Vec3::UnitZ()).toRotationMatrix();
      half = r.cwiseAbs() * p.half_extents;
    }
    out.emplace_back(c - half, c + half);
  }
  return out;
}

double YcbShape::LowestPoint(const Pose& pose) const {
  double z = 1e300;
  for (const auto& [lo, hi] : PieceBoxes(pose)) z = std::min(z, lo.z());
  return z;
}

std::shared_ptr<const YcbShape> PrimitiveYcbShape(ObjectKind kind) {
  static const std::map<ObjectKind, std::shared_ptr<const YcbShape>> shapes = [] {
    std::map<ObjectKind, std::shared_ptr<const YcbShape>> m;
    for (ObjectKind k : YcbKinds()) {
      const YcbObjectInfo& info = YcbInfo(k);
      auto s = std::make_shared<YcbShape>();
      s->kind = k;
      SetBounds(*s, info.bounds_min, info.bounds_max);
      s->primitives = info.pieces;
      m.emplace(k, std::move(s));
    }
    return m;
  }();
  IFL_CHECK(shapes.contains(kind), "not a YCB kind: {}", ObjectKindName(kind));
  return shapes.at(kind);
}

Result<std::shared_ptr<const YcbShape>> LoadYcbShape(const std::string& mesh_dir, ObjectKind kind) {
  if (mesh_dir.empty()) return PrimitiveYcbShape(kind);
  static std::mutex mu;
  static std::map<std::pair<std::string, ObjectKind>, std::shared_ptr<const YcbShape>> loaded;
  const std::lock_guard lock(mu);
  const auto key = std::make_pair(mesh_dir, kind);
  if (auto it = loaded.find(key); it != loaded.end()) return it->second;
  const std::filesystem::path file = std::filesystem::path(mesh_dir) /
                                     std::string(YcbInfo(kind).folder) / "google_16k" /
                                     "nontextured.ply";
  IFL_ASSIGN_OR_RETURN(YcbShape s, ShapeFromMesh(file));
  s.kind = kind;
  s.file = file.string();
  auto shared = std::make_shared<const YcbShape>(std::move(s));
  loaded.emplace(key, shared);
  return shared;
}

std::shared_ptr<const YcbShape> YcbShapeOf(const Scene& scene, ObjectKind kind) {
  auto s = LoadYcbShape(scene.ycb_mesh_dir, kind);
  IFL_CHECK(s.has_value(), "the YCB geometry was not loaded: {}", s.error().ToString());
  return *s;
}

std::filesystem::path YcbPieceCacheDir() {
  if (const char* p = std::getenv("IFL_YCB_PIECE_CACHE"); p && *p) return p;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
    return std::filesystem::path(xdg) / "instructflow" / "ycb-pieces";
  }
  const char* home = std::getenv("HOME");
  return std::filesystem::path(home && *home ? home : ".") / ".cache" / "instructflow" /
         "ycb-pieces";
}

Json YcbGeometryRecord(const Scene& scene) {
  if (scene.ycb_mesh_dir.empty()) return Json{{"source", "primitives"}};
  Json objects = Json::object();
  for (const SceneObject& o : scene.objects) {
    if (!IsYcb(o.kind)) continue;
    const std::string category(ObjectKindName(o.kind));
    if (objects.contains(category)) continue;
    auto s = LoadYcbShape(scene.ycb_mesh_dir, o.kind);
    if (!s) {
      objects[category] = Json{{"error", s.error().ToString()}};
      continue;
    }
    const YcbShape& shape = **s;
    objects[category] = Json{{"file", shape.file},
                             {"sha256", shape.sha256},
                             {"extent", VecJson(shape.extents)},
                             {"com_height", shape.com_height},
                             {"fidelity", ToJson(shape.fidelity)}};
  }
  return Json{{"source", "meshes"}, {"dir", scene.ycb_mesh_dir}, {"objects", std::move(objects)}};
}

}  // namespace ifl::sim
