// The drawing domain's canvas as a picture, with cairo (Debian libcairo2-dev): the obstacles
// as filled circles with their names beside them, the drawn strokes as dark lines, on the canvas
// square [0, 100]² (y up, as the turtle's coordinates). SVG for documents, PNG (through lodepng, as
// the scene pictures) for the HTML report. The same canvas and size give the same bytes.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/error.h"
#include "render/image.h"

namespace ifl::render {

struct CanvasObstacle {
  std::string name;
  double x = 0.0, y = 0.0, radius = 0.0;  // canvas units
  std::array<double, 3> rgb = {0.5, 0.5, 0.5};
};

struct Canvas {
  double min = 0.0, max = 100.0;  // the square's bounds (canvas units)
  std::vector<CanvasObstacle> obstacles;
  std::vector<std::array<double, 4>> lines;  // x1, y1, x2, y2
};

struct CanvasOptions {
  int size = 480;  // pixels (SVG: points) of the square picture
};

// Where a canvas point is drawn, in pixels from the top-left corner.
std::array<double, 2> CanvasPixel(const Canvas& canvas, double x, double y,
                                  const CanvasOptions& options = {});

Result<std::string> CanvasSvg(const Canvas& canvas, const CanvasOptions& options = {});
Result<Image> CanvasImage(const Canvas& canvas, const CanvasOptions& options = {});

}  // namespace ifl::render
