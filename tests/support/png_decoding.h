// A PNG read back with libpng's simplified API, for the tests of the thumbnails: its pixels as
// RGBA and its size, or nothing when the bytes are no PNG.
#pragma once

#include <png.h>

#include <cstdint>
#include <string>
#include <vector>

namespace reebdex::testing {

inline std::vector<std::uint8_t> decoded_png(const std::string& file, int* width, int* height) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, file.data(), file.size())) return {};
  png.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr)) return {};
  *width = int(png.width);
  *height = int(png.height);
  return pixels;
}

}  // namespace reebdex::testing
