#include "cli/episode_report.h"

#include <fmt/format.h>

#include "domains/drawing/canvas.h"
#include "domains/drawing/obstacle.h"
#include "domains/drawing/turtle_state.h"
#include "domains/scene_json.h"
#include "llm/message.h"
#include "render/scene_renderer.h"
#include "render/world_state_json.h"
#include "report/episode_html.h"

namespace ifl::cli {

namespace {

constexpr render::RenderOptions kReportPicture = {.width = 480, .height = 360};

Result<report::ReportImage> Picture(render::SceneRenderer& renderer, const sim::WorldState& state,
                                    render::View view, const std::string& what) {
  IFL_ASSIGN_OR_RETURN(render::Image image, renderer.Render(state, view));
  IFL_ASSIGN_OR_RETURN(std::string png, render::EncodePng(image));
  return report::ReportImage{fmt::format("{}, {} view", what, render::ViewName(view)),
                             llm::EncodeBase64(png)};
}

Result<report::ReportImage> CanvasPicture(const Json& turtle_state, const std::string& where,
                                          const std::string& caption) {
  IFL_ASSIGN_OR_RETURN(render::Canvas canvas, CanvasFromJson(turtle_state, where));
  IFL_ASSIGN_OR_RETURN(render::Image image, render::CanvasImage(canvas, {.size = 360}));
  IFL_ASSIGN_OR_RETURN(std::string png, render::EncodePng(image));
  return report::ReportImage{caption, llm::EncodeBase64(png)};
}

// Calls visit(round number, final state, its location) for every executed round of a record.
template <typename Visit>
void ForEachExecutedRound(const Json& record, const std::string& where, Visit visit) {
  if (!record.contains("rounds") || !record["rounds"].is_array()) return;
  const Json& rounds = record["rounds"];
  for (std::size_t i = 0; i < rounds.size(); ++i) {
    const Json& r = rounds[i];
    if (!r.is_object() || !r.contains("check") || !r["check"].is_object()) continue;
    const Json& check = r["check"];
    if (!check.contains("execution") || !check["execution"].is_object() ||
        !check["execution"].contains("final_state")) {
      continue;
    }
    visit(r.value("round", int(i)), check["execution"]["final_state"],
          fmt::format("{}#/rounds/{}/check/execution/final_state", where, i));
  }
}

// Drawing: the canvas of the scene and the drawn canvas of every executed round (cairo).
report::EpisodeImages CanvasPictures(const Json& record, const std::string& where) {
  report::EpisodeImages images;
  auto scene = CanvasPicture(record["scene"], where + "#/scene", "The canvas before round 0");
  if (!scene) {
    images.note = "No pictures: " + scene.error().ToString();
    return images;
  }
  images.scene.push_back(std::move(*scene));
  ForEachExecutedRound(record, where, [&](int k, const Json& final_state, const std::string& at) {
    auto p = CanvasPicture(final_state, at, fmt::format("The canvas after executing round {}", k));
    if (p) images.after[k].push_back(std::move(*p));
  });
  return images;
}

// Pictures of the scene and of every executed round, or a note saying why there are none.
report::EpisodeImages Pictures(const Json& record, const std::string& where) {
  report::EpisodeImages images;
  if (!record.contains("scene") || !record["scene"].is_object()) {
    images.note = "No pictures: the record keeps no scene.";
    return images;
  }
  if (record.value("domain", "") == "drawing") return CanvasPictures(record, where);
  auto scene = domains::SceneFromJson(record["scene"], where + "#/scene");
  if (!scene) {
    images.note = "No pictures: " + scene.error().ToString();
    return images;
  }
  auto renderer = render::SceneRenderer::Create(*scene, kReportPicture);
  if (!renderer) {
    images.note = "No pictures: " + renderer.error().ToString();
    return images;
  }
  for (render::View view : render::kViews) {
    auto p = Picture(**renderer, render::InitialState(*scene), view, "Before round 0");
    if (!p) {
      images.note = "No pictures: " + p.error().ToString();
      images.scene.clear();
      return images;
    }
    images.scene.push_back(std::move(*p));
  }
  ForEachExecutedRound(record, where, [&](int k, const Json& final_state, const std::string& at) {
    auto state = render::WorldStateFromJson(final_state, at);
    if (!state) return;
    for (render::View view : render::kViews) {
      auto p = Picture(**renderer, *state, view, fmt::format("After executing round {}", k));
      if (p) images.after[k].push_back(std::move(*p));
    }
  });
  return images;
}

}  // namespace

Result<render::Canvas> CanvasFromJson(const Json& turtle_state, std::string_view where) {
  IFL_ASSIGN_OR_RETURN(drawing::TurtleState state,
                       drawing::TurtleStateFromJson(turtle_state, where));
  render::Canvas canvas;
  canvas.min = drawing::kCanvasMin;
  canvas.max = drawing::kCanvasMax;
  for (const drawing::Obstacle& o : state.obstacles) {
    render::CanvasObstacle c{o.name, o.x_pos, o.y_pos, o.radius, {0.5, 0.5, 0.5}};
    if (const drawing::ObstacleColor* color = drawing::FindObstacleColor(o.color)) {
      c.rgb = {color->rgba[0], color->rgba[1], color->rgba[2]};
    }
    canvas.obstacles.push_back(std::move(c));
  }
  for (const drawing::DrawnLine& l : state.drawn_lines) {
    canvas.lines.push_back({l.p1_x, l.p1_y, l.p2_x, l.p2_y});
  }
  return canvas;
}

std::filesystem::path ReportPathFor(const std::filesystem::path& record_path) {
  std::filesystem::path p = record_path;
  return p.replace_extension(".html");
}

Status WriteEpisodeReport(const Json& record, const std::filesystem::path& html,
                          const std::string& where, bool pictures) {
  // Checked before any rendering: a file that is not a record fails fast.
  if (auto ok = report::CheckEpisodeRecord(record); !ok) {
    return std::unexpected(ok.error().WithContext(where));
  }
  report::EpisodeImages images;
  if (pictures) {
    images = Pictures(record, where);
  } else {
    images.note = "No pictures (written with --no-pictures).";
  }
  IFL_ASSIGN_OR_RETURN(std::string page, report::EpisodeHtml(record, images));
  return WriteFileAtomic(html, page);
}

}  // namespace ifl::cli
