#include "render/canvas.h"

#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <numbers>

namespace ifl::render {

namespace {

constexpr double kMarginFraction = 0.05;  // of the picture, around the canvas square

struct Geometry {
  double offset, scale, size;
};

Geometry GeometryOf(const Canvas& canvas, const CanvasOptions& options) {
  const double size = options.size;
  const double margin = size * kMarginFraction;
  return {margin, (size - 2 * margin) / (canvas.max - canvas.min), size};
}

void Draw(cairo_t* cr, const Canvas& canvas, const CanvasOptions& options) {
  const Geometry g = GeometryOf(canvas, options);
  auto px = [&](double x, double y) { return CanvasPixel(canvas, x, y, options); };
  // Background, then the canvas square with a light grid every 10 units.
  cairo_set_source_rgb(cr, 0.93, 0.93, 0.93);
  cairo_paint(cr);
  const auto [x0, y0] = px(canvas.min, canvas.max);
  const double side = (canvas.max - canvas.min) * g.scale;
  cairo_rectangle(cr, x0, y0, side, side);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
  cairo_set_line_width(cr, 0.5);
  for (double v = canvas.min + 10.0; v < canvas.max - 1e-9; v += 10.0) {
    const auto [ax, ay] = px(v, canvas.min);
    const auto [bx, by] = px(v, canvas.max);
    cairo_move_to(cr, ax, ay);
    cairo_line_to(cr, bx, by);
    const auto [cx, cy] = px(canvas.min, v);
    const auto [dx, dy] = px(canvas.max, v);
    cairo_move_to(cr, cx, cy);
    cairo_line_to(cr, dx, dy);
  }
  cairo_stroke(cr);
  // Obstacles: filled circles with a darker rim and the name beside.
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, std::max(8.0, g.size / 48.0));
  for (const CanvasObstacle& o : canvas.obstacles) {
    const auto [cx, cy] = px(o.x, o.y);
    cairo_new_path(cr);  // not from where the last label ended
    cairo_arc(cr, cx, cy, o.radius * g.scale, 0.0, 2 * std::numbers::pi);
    cairo_set_source_rgb(cr, o.rgb[0], o.rgb[1], o.rgb[2]);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, o.rgb[0] * 0.6, o.rgb[1] * 0.6, o.rgb[2] * 0.6);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_move_to(cr, cx + o.radius * g.scale + 2.0, cy + 3.0);
    cairo_show_text(cr, o.name.c_str());
  }
  // The drawn strokes, with round ends so that a polyline looks joined.
  cairo_set_source_rgb(cr, 0.08, 0.08, 0.25);
  cairo_set_line_width(cr, std::max(1.5, g.size / 200.0));
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const auto& l : canvas.lines) {
    const auto [ax, ay] = px(l[0], l[1]);
    const auto [bx, by] = px(l[2], l[3]);
    cairo_move_to(cr, ax, ay);
    cairo_line_to(cr, bx, by);
    cairo_stroke(cr);
  }
}

cairo_status_t AppendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

Status CheckOptions(const Canvas& canvas, const CanvasOptions& options) {
  if (options.size < 16 || options.size > 8192) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("canvas picture size {} (16 to 8192 pixels)", options.size));
  }
  if (!(canvas.max > canvas.min)) {
    return MakeError(ErrorCode::kInvalidArgument, "canvas bounds: max must exceed min");
  }
  return {};
}

}  // namespace

std::array<double, 2> CanvasPixel(const Canvas& canvas, double x, double y,
                                  const CanvasOptions& options) {
  const Geometry g = GeometryOf(canvas, options);
  return {g.offset + (x - canvas.min) * g.scale, g.size - g.offset - (y - canvas.min) * g.scale};
}

Result<std::string> CanvasSvg(const Canvas& canvas, const CanvasOptions& options) {
  IFL_TRY(CheckOptions(canvas, options));
  std::string out;
  cairo_surface_t* surface =
      cairo_svg_surface_create_for_stream(AppendToString, &out, options.size, options.size);
  cairo_t* cr = cairo_create(surface);
  Draw(cr, canvas, options);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);  // flushes the document into `out`
  cairo_surface_destroy(surface);
  // cairo numbers its surfaces process-wide (id="surface18"): one fixed id keeps the bytes equal.
  if (const auto at = out.find("<g id=\"surface"); at != std::string::npos) {
    const auto end = out.find('"', at + 7);
    if (end != std::string::npos) out.replace(at + 7, end - (at + 7), "canvas");
  }
  if (status != CAIRO_STATUS_SUCCESS) {
    return MakeError(ErrorCode::kInternal,
                     fmt::format("cairo: {}", cairo_status_to_string(status)));
  }
  return out;
}

Result<Image> CanvasImage(const Canvas& canvas, const CanvasOptions& options) {
  IFL_TRY(CheckOptions(canvas, options));
  cairo_surface_t* surface =
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, options.size, options.size);
  cairo_t* cr = cairo_create(surface);
  Draw(cr, canvas, options);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  Image image;
  if (status == CAIRO_STATUS_SUCCESS) {
    image.width = options.size;
    image.height = options.size;
    image.rgb.resize(std::size_t(options.size) * options.size * 3);
    const unsigned char* data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    for (int row = 0; row < options.size; ++row) {
      const auto* line = reinterpret_cast<const std::uint32_t*>(data + std::size_t(row) * stride);
      for (int col = 0; col < options.size; ++col) {
        const std::uint32_t p = line[col];  // native-endian 0x00RRGGBB
        std::uint8_t* out = &image.rgb[(std::size_t(row) * options.size + col) * 3];
        out[0] = std::uint8_t((p >> 16) & 0xff);
        out[1] = std::uint8_t((p >> 8) & 0xff);
        out[2] = std::uint8_t(p & 0xff);
      }
    }
  }
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    return MakeError(ErrorCode::kInternal,
                     fmt::format("cairo: {}", cairo_status_to_string(status)));
  }
  return image;
}

}  // namespace ifl::render
