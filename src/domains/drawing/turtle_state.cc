#include "domains/drawing/turtle_state.h"

#include <fmt/format.h>

#include <cmath>

namespace ifl::drawing {

const Obstacle* TurtleState::Find(std::string_view name) const {
  for (const Obstacle& o : obstacles) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

const Obstacle* TurtleState::Largest() const {
  const Obstacle* best = nullptr;
  for (const Obstacle& o : obstacles) {
    if (best == nullptr || o.radius > best->radius) best = &o;
  }
  return best;
}

std::vector<Segment> TurtleState::Segments() const {
  std::vector<Segment> out;
  out.reserve(drawn_lines.size());
  for (const DrawnLine& l : drawn_lines) out.push_back(l.segment());
  return out;
}

std::string TurtleState::ToString() const {
  std::string out = "TurtleState(obstacles=[";
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (i > 0) out += ", ";
    out += obstacles[i].ToString();
  }
  return out + "])";
}

Json ToJson(const TurtleState& state) {
  Json obstacles = Json::array();
  for (const Obstacle& o : state.obstacles) {
    obstacles.push_back(Json{{"name", o.name},
                             {"x_pos", o.x_pos},
                             {"y_pos", o.y_pos},
                             {"radius", o.radius},
                             {"color", o.color}});
  }
  Json lines = Json::array();
  for (const DrawnLine& l : state.drawn_lines) {
    lines.push_back(Json::array({l.p1_x, l.p1_y, l.p2_x, l.p2_y}));
  }
  return Json{{"domain", "drawing"}, {"obstacles", obstacles}, {"drawn_lines", lines}};
}

namespace {

Result<double> FiniteNumber(const Json& object, std::string_view key, const std::string& where) {
  IFL_ASSIGN_OR_RETURN(double v, Field<double>(object, key, where));
  if (!std::isfinite(v)) {
    return MakeError(ErrorCode::kParse, fmt::format("'{}' must be a finite number", key), where);
  }
  return v;
}

std::string ColorList() {
  std::string out;
  for (const ObstacleColor& c : kObstacleColors) {
    if (!out.empty()) out += ", ";
    out += c.name;
  }
  return out;
}

}  // namespace

Result<TurtleState> TurtleStateFromJson(const Json& j, std::string_view where) {
  const std::string base(where);
  if (!j.is_object()) return MakeError(ErrorCode::kParse, "expected a JSON object", base);
  if (j.contains("domain")) {
    if (!j["domain"].is_string() || j["domain"].get<std::string>() != "drawing") {
      return MakeError(ErrorCode::kParse, "'domain' must be \"drawing\"", base + ".domain");
    }
  }
  if (!j.contains("obstacles") || !j["obstacles"].is_array()) {
    return MakeError(ErrorCode::kParse, "missing array field 'obstacles'", base);
  }
  TurtleState state;
  const Json& obstacles = j["obstacles"];
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const std::string at = fmt::format("{}.obstacles[{}]", base, i);
    const Json& o = obstacles[i];
    Obstacle obstacle;
    IFL_ASSIGN_OR_RETURN(obstacle.name, Field<std::string>(o, "name", at));
    if (obstacle.name.empty()) {
      return MakeError(ErrorCode::kParse, "'name' must not be empty", at + ".name");
    }
    if (state.Find(obstacle.name) != nullptr) {
      return MakeError(ErrorCode::kParse,
                       fmt::format("duplicate obstacle name '{}'", obstacle.name), at + ".name");
    }
    IFL_ASSIGN_OR_RETURN(obstacle.x_pos, FiniteNumber(o, "x_pos", at));
    IFL_ASSIGN_OR_RETURN(obstacle.y_pos, FiniteNumber(o, "y_pos", at));
    IFL_ASSIGN_OR_RETURN(obstacle.radius, FiniteNumber(o, "radius", at));
    if (obstacle.radius <= 0.0) {
      return MakeError(ErrorCode::kParse, "'radius' must be positive", at + ".radius");
    }
    IFL_ASSIGN_OR_RETURN(obstacle.color, Field<std::string>(o, "color", at));
    if (FindObstacleColor(obstacle.color) == nullptr) {
      return MakeError(
          ErrorCode::kParse,
          fmt::format("unknown colour '{}' (expected one of {})", obstacle.color, ColorList()),
          at + ".color");
    }
    state.obstacles.push_back(std::move(obstacle));
  }
  if (j.contains("drawn_lines")) {
    const Json& lines = j["drawn_lines"];
    if (!lines.is_array()) {
      return MakeError(ErrorCode::kParse, "'drawn_lines' must be an array", base + ".drawn_lines");
    }
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const std::string at = fmt::format("{}.drawn_lines[{}]", base, i);
      const Json& l = lines[i];
      if (!l.is_array() || l.size() != 4) {
        return MakeError(ErrorCode::kParse, "a drawn line must be [x1, y1, x2, y2]", at);
      }
      double v[4];
      for (std::size_t k = 0; k < 4; ++k) {
        if (!l[k].is_number() || !std::isfinite(l[k].get<double>())) {
          return MakeError(ErrorCode::kParse, "coordinates must be finite numbers",
                           fmt::format("{}[{}]", at, k));
        }
        v[k] = l[k].get<double>();
      }
      state.drawn_lines.push_back({v[0], v[1], v[2], v[3]});
    }
  }
  return state;
}

Result<TurtleState> LoadTurtleState(const std::filesystem::path& path) {
  IFL_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  IFL_ASSIGN_OR_RETURN(Json j, ParseJson(text, path.string()));
  return TurtleStateFromJson(j, path.string());
}

}  // namespace ifl::drawing
