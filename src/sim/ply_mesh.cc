#include "sim/ply_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

namespace ifl::sim {

namespace {

enum class Format { kAscii, kBinaryLittle, kBinaryBig };

struct Property {
  std::string name;
  std::string type;        // scalar type, or the item type of a list
  std::string count_type;  // non-empty for lists
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

int TypeSize(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

// Reads one binary scalar of PLY type `t` as a double.
bool ReadBinary(std::istream& in, const std::string& t, bool big_endian, double& out) {
  const int n = TypeSize(t);
  unsigned char b[8];
  if (n == 0 || !in.read(reinterpret_cast<char*>(b), n)) return false;
  if (big_endian != (std::endian::native == std::endian::big)) std::reverse(b, b + n);
  if (t == "char" || t == "int8") {
    out = static_cast<std::int8_t>(b[0]);
  } else if (t == "uchar" || t == "uint8") {
    out = b[0];
  } else if (t == "short" || t == "int16") {
    std::int16_t v;
    std::memcpy(&v, b, 2);
    out = v;
  } else if (t == "ushort" || t == "uint16") {
    std::uint16_t v;
    std::memcpy(&v, b, 2);
    out = v;
  } else if (t == "int" || t == "int32") {
    std::int32_t v;
    std::memcpy(&v, b, 4);
    out = v;
  } else if (t == "uint" || t == "uint32") {
    std::uint32_t v;
    std::memcpy(&v, b, 4);
    out = v;
  } else if (t == "float" || t == "float32") {
    float v;
    std::memcpy(&v, b, 4);
    out = static_cast<double>(v);
  } else {
    double v;
    std::memcpy(&v, b, 8);
    out = v;
  }
  return true;
}

}  // namespace

Result<TriangleMesh> ReadPly(const std::filesystem::path& path) {
  const std::string where = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) return MakeError(ErrorCode::kNotFound, "cannot open the mesh file", where);
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) {
    return MakeError(ErrorCode::kParse, "not a PLY file (no 'ply' magic line)", where);
  }
  Format format = Format::kAscii;
  std::vector<Element> elements;
  int line_no = 1;
  bool header_done = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    const std::string at = fmt::format("{}:{}", where, line_no);
    if (word == "format") {
      std::string f;
      ls >> f;
      if (f == "ascii") {
        format = Format::kAscii;
      } else if (f == "binary_little_endian") {
        format = Format::kBinaryLittle;
      } else if (f == "binary_big_endian") {
        format = Format::kBinaryBig;
      } else {
        return MakeError(ErrorCode::kParse, fmt::format("unknown PLY format '{}'", f), at);
      }
    } else if (word == "element") {
      Element e;
      ls >> e.name >> e.count;
      if (!ls) return MakeError(ErrorCode::kParse, "bad element line", at);
      elements.push_back(std::move(e));
    } else if (word == "property") {
      if (elements.empty()) return MakeError(ErrorCode::kParse, "property before element", at);
      Property p;
      std::string t;
      ls >> t;
      if (t == "list") {
        ls >> p.count_type >> p.type >> p.name;
        if (TypeSize(p.count_type) == 0) {
          return MakeError(ErrorCode::kParse, "bad list count type", at);
        }
      } else {
        p.type = t;
        ls >> p.name;
      }
      if (!ls || TypeSize(p.type) == 0) {
        return MakeError(ErrorCode::kParse, fmt::format("bad property line '{}'", line), at);
      }
      elements.back().properties.push_back(std::move(p));
    } else if (word == "end_header") {
      header_done = true;
      break;
    }  // comment, obj_info: ignored
  }
  if (!header_done) return MakeError(ErrorCode::kParse, "no end_header", where);

  TriangleMesh mesh;
  bool have_vertices = false, have_faces = false;
  for (const Element& e : elements) {
    const bool is_vertex = e.name == "vertex";
    const bool is_face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, iface = -1;
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const auto& p = e.properties[k];
      const int ki = static_cast<int>(k);
      if (p.count_type.empty() && p.name == "x") ix = ki;
      if (p.count_type.empty() && p.name == "y") iy = ki;
      if (p.count_type.empty() && p.name == "z") iz = ki;
      if (!p.count_type.empty() && (p.name == "vertex_indices" || p.name == "vertex_index"))
        iface = ki;
    }
    if (is_vertex && (ix < 0 || iy < 0 || iz < 0)) {
      return MakeError(ErrorCode::kParse, "vertex element without x, y, z", where);
    }
    if (is_face && iface < 0) {
      return MakeError(ErrorCode::kParse, "face element without vertex_indices", where);
    }
    have_vertices |= is_vertex;
    have_faces |= is_face;
    for (std::size_t r = 0; r < e.count; ++r) {
      std::vector<double> scalars(e.properties.size(), 0.0);
      std::vector<int> list;
      std::istringstream row;
      if (format == Format::kAscii) {
        if (!std::getline(in, line)) {
          return MakeError(ErrorCode::kParse,
                           fmt::format("truncated: {} {} of {} missing", e.name, r, e.count),
                           where);
        }
        row.str(line);
      }
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const auto& p = e.properties[k];
        const auto read = [&](const std::string& t, double& v) {
          if (format == Format::kAscii) return static_cast<bool>(row >> v);
          return ReadBinary(in, t, format == Format::kBinaryBig, v);
        };
        if (p.count_type.empty()) {
          if (!read(p.type, scalars[k])) {
            return MakeError(ErrorCode::kParse,
                             fmt::format("truncated or bad {} {} (property {})", e.name, r, p.name),
                             where);
          }
        } else {
          double n = 0;
          if (!read(p.count_type, n) || n < 0) {
            return MakeError(ErrorCode::kParse, fmt::format("bad list length in {} {}", e.name, r),
                             where);
          }
          for (int i = 0; i < static_cast<int>(n); ++i) {
            double v = 0;
            if (!read(p.type, v)) {
              return MakeError(ErrorCode::kParse, fmt::format("truncated list in {} {}", e.name, r),
                               where);
            }
            if (static_cast<int>(k) == iface) list.push_back(static_cast<int>(v));
          }
        }
      }
      if (is_vertex) {
        mesh.vertices.emplace_back(scalars[ix], scalars[iy], scalars[iz]);
        if (!mesh.vertices.back().allFinite()) {
          return MakeError(ErrorCode::kParse, fmt::format("vertex {} is not finite", r), where);
        }
      } else if (is_face) {
        for (std::size_t i = 2; i < list.size(); ++i) {
          mesh.triangles.push_back({list[0], list[i - 1], list[i]});
        }
      }
    }
  }
  if (!have_vertices || mesh.vertices.size() < 4) {
    return MakeError(ErrorCode::kParse, "the mesh needs at least 4 vertices", where);
  }
  if (!have_faces || mesh.triangles.empty()) {
    return MakeError(ErrorCode::kParse, "the mesh has no faces", where);
  }
  const int nv = static_cast<int>(mesh.vertices.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int v : mesh.triangles[f]) {
      if (v < 0 || v >= nv) {
        return MakeError(ErrorCode::kParse, fmt::format("face {} uses vertex {} of {}", f, v, nv),
                         where);
      }
    }
  }
  return mesh;
}

Vec3 VolumeCentroid(const TriangleMesh& mesh) {
  double volume = 0.0;
  Vec3 moment = Vec3::Zero();
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const double v = a.dot(b.cross(c)) / 6.0;  // signed tetrahedron with the origin
    volume += v;
    moment += v * (a + b + c) / 4.0;
  }
  if (std::abs(volume) < 1e-12) {
    Vec3 mean = Vec3::Zero();
    for (const auto& v : mesh.vertices) mean += v;
    return mean / static_cast<double>(mesh.vertices.size());
  }
  return moment / volume;
}

}  // namespace ifl::sim
