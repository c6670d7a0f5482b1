#include "render/image.h"

#include <fmt/format.h>
#include <lodepng.h>

#include "core/check.h"
#include "core/json.h"

namespace ifl::render {

Rgb Image::At(int column, int row) const {
  IFL_CHECK(column >= 0 && column < width && row >= 0 && row < height,
            "pixel ({}, {}) outside a {}x{} image", column, row, width, height);
  const std::size_t i = (std::size_t(row) * std::size_t(width) + std::size_t(column)) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

Result<std::string> EncodePng(const Image& image) {
  IFL_CHECK(image.rgb.size() == std::size_t(image.width) * std::size_t(image.height) * 3,
            "image buffer of {} bytes for {}x{}", image.rgb.size(), image.width, image.height);
  std::vector<unsigned char> out;
  const unsigned err =
      lodepng::encode(out, image.rgb, unsigned(image.width), unsigned(image.height), LCT_RGB, 8);
  if (err != 0) {
    return MakeError(ErrorCode::kInternal,
                     fmt::format("PNG encoding failed: {}", lodepng_error_text(err)));
  }
  return std::string(out.begin(), out.end());
}

Result<Image> DecodePng(std::string_view png, std::string_view where) {
  std::vector<unsigned char> pixels;
  unsigned w = 0, h = 0;
  const unsigned err = lodepng::decode(
      pixels, w, h, reinterpret_cast<const unsigned char*>(png.data()), png.size(), LCT_RGB, 8);
  if (err != 0) {
    return MakeError(ErrorCode::kParse, fmt::format("not a PNG: {}", lodepng_error_text(err)),
                     std::string(where));
  }
  return Image{int(w), int(h), std::move(pixels)};
}

Status WritePng(const Image& image, const std::filesystem::path& path) {
  IFL_ASSIGN_OR_RETURN(std::string png, EncodePng(image));
  return WriteFileAtomic(path, png);
}

}  // namespace ifl::render
