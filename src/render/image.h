// An RGB image (8 bits per channel, rows top to bottom) and its PNG form (lodepng, Debian's
// liblodepng-dev).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace ifl::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes, row 0 at the top

  // The pixel in `column`, `row` (IFL_CHECK-fails outside the image).
  Rgb At(int column, int row) const;
  bool operator==(const Image&) const = default;
};

// The PNG file's bytes.
Result<std::string> EncodePng(const Image& image);
// `where` names the input in errors.
Result<Image> DecodePng(std::string_view png, std::string_view where);
// Writes the PNG atomically.
Status WritePng(const Image& image, const std::filesystem::path& path);

}  // namespace ifl::render
