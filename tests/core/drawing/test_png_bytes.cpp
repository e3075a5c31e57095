// core/drawing/png_bytes.h: what it writes is a PNG that libpng reads back to the very pixels
// given (transparency included), and an image without its pixels is refused, not encoded.
#include <gtest/gtest.h>

#include "core/drawing/png_bytes.h"
#include "support/png_decoding.h"

namespace reebdex {
namespace {

TEST(PngBytes, ReadsBackToTheSamePixels) {
  RgbaImage image{5, 3, {}};
  for (int i = 0; i < 15; ++i)
    for (int c = 0; c < 4; ++c) image.pixels.push_back(std::uint8_t(17 * i + 60 * c));
  image.pixels[3] = 0;  // one transparent pixel
  const auto png = png_bytes(image);
  ASSERT_TRUE(png) << png.error().message;
  EXPECT_EQ(png->substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  int width = 0, height = 0;
  EXPECT_EQ(testing::decoded_png(*png, &width, &height), image.pixels);
  EXPECT_EQ(width, 5);
  EXPECT_EQ(height, 3);
}

TEST(PngBytes, RefusesAnImageWithoutItsPixels) {
  const auto png = png_bytes(RgbaImage{4, 4, std::vector<std::uint8_t>(10)});
  ASSERT_FALSE(png);
  EXPECT_EQ(png.error().code, "png_failed");
  EXPECT_FALSE(png_bytes(RgbaImage{0, 0, {}}));
}

}  // namespace
}  // namespace reebdex
