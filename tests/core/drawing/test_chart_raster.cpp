// core/drawing/chart_raster.h on a generated body with limbs: the shape fills the picture's middle
// and leaves its corners transparent, every pixel drawn is a chart's colour shaded as in the SVG,
// and what a pixel shows is the chart (face_charts) of the nearest triangle along the view (found
// here by casting a ray through the pixel against every triangle, independently of the depth
// buffer).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>
#include <set>

#include "core/drawing/chart_colour.h"
#include "core/drawing/chart_raster.h"
#include "core/drawing/segmentation_svg.h"
#include "core/reeb/face_charts.h"
#include "core/signatures/shape_signature.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

constexpr int kSize = 64;

double axis(Vec3 p, int a) {
  return a == 0 ? p.x : a == 1 ? p.y : p.z;
}

std::array<int, 4> pixel(const RgbaImage& image, int x, int y) {
  const std::size_t at = 4 * (std::size_t(y) * std::size_t(image.width) + std::size_t(x));
  return {image.pixels[at], image.pixels[at + 1], image.pixels[at + 2], image.pixels[at + 3]};
}

// Whether an opaque pixel's colour is chart c's colour times some shade in [0.35, 1].
bool shaded_chart_colour(const std::array<int, 4>& p, int chart) {
  const std::array<int, 3> rgb = chart_colour(chart);
  for (int i = 0; i < 3; ++i) {
    if (rgb[i] == 0) {
      if (p[i] != 0) return false;
      continue;
    }
    const double shade = p[i] / double(rgb[i]);
    if (shade < 0.34 || shade > 1.01) return false;
  }
  return true;
}

class ChartRaster : public ::testing::Test {
 protected:
  void SetUp() override {
    auto s = compute_shape_signature(body_, 0);
    ASSERT_TRUE(s) << s.error().message;
    signature_ = std::move(*s);
    image_ = chart_raster(body_, signature_.f, signature_.partition, kSize);
  }
  const TriangleMesh body_ = shapes::body_with_limbs(4, 24);
  ShapeSignature signature_;
  RgbaImage image_;
};

TEST_F(ChartRaster, FillsTheMiddleLeavesTheCornersTransparent) {
  ASSERT_EQ(image_.width, kSize);
  ASSERT_EQ(image_.height, kSize);
  ASSERT_EQ(image_.pixels.size(), std::size_t(4 * kSize * kSize));
  EXPECT_EQ(pixel(image_, 0, 0)[3], 0);
  EXPECT_EQ(pixel(image_, kSize - 1, kSize - 1)[3], 0);
  EXPECT_EQ(pixel(image_, kSize / 2, kSize / 2)[3], 255);
  int opaque = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) opaque += pixel(image_, x, y)[3] == 255;
  EXPECT_GT(opaque, kSize * kSize / 10);
}

// Each pixel is the chart of the nearest triangle its centre's ray meets (barycentric coordinates
// in the view plane against every triangle), in that chart's colour.
TEST_F(ChartRaster, EachPixelShowsTheNearestChartAlongTheView) {
  const SegmentationView view = segmentation_view(body_);
  const std::vector<int> charts = face_charts(body_, signature_.f, signature_.partition);
  std::array<double, 3> low{INFINITY, INFINITY, INFINITY}, high{-INFINITY, -INFINITY, -INFINITY};
  for (const Vec3& p : body_.positions)
    for (int a = 0; a < 3; ++a)
      low[a] = std::min(low[a], axis(p, a)), high[a] = std::max(high[a], axis(p, a));
  const double extent = std::max(high[view.right] - low[view.right], high[view.up] - low[view.up]);
  const double scale = kSize * (1 - 2.0 / 16) / extent;
  const bool cyclic = (view.up - view.right + 3) % 3 == 1;
  std::set<int> charts_seen;
  int checked = 0, agreeing = 0;
  for (int y = 2; y < kSize; y += 5) {
    for (int x = 2; x < kSize; x += 5) {
      // The ray through the pixel's centre, from the viewer's side, in model coordinates.
      const double r = (low[view.right] + high[view.right]) / 2 + (x + 0.5 - kSize / 2.0) / scale;
      const double u = (low[view.up] + high[view.up]) / 2 - (y + 0.5 - kSize / 2.0) / scale;
      std::optional<std::pair<double, int>> nearest;  // (nearness, chart)
      for (int triangle = 0; triangle < body_.triangle_count(); ++triangle) {
        const auto& [i, j, k] = body_.triangles[std::size_t(triangle)];
        const std::array<Vec3, 3> t{body_.positions[std::size_t(i)],
                                    body_.positions[std::size_t(j)],
                                    body_.positions[std::size_t(k)]};
        const double ax = axis(t[0], view.right) - r, ay = axis(t[0], view.up) - u;
        const double bx = axis(t[1], view.right) - r, by = axis(t[1], view.up) - u;
        const double cx = axis(t[2], view.right) - r, cy = axis(t[2], view.up) - u;
        const double area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
        if (area == 0) continue;
        const double wa = (bx * cy - by * cx) / area, wb = (cx * ay - cy * ax) / area;
        const double wc = 1 - wa - wb;
        if (wa < 0 || wb < 0 || wc < 0) continue;
        const double depth = wa * axis(t[0], view.forward) + wb * axis(t[1], view.forward) +
                             wc * axis(t[2], view.forward);
        const double near = cyclic ? depth : -depth;
        if (!nearest || near > nearest->first)
          nearest = std::pair{near, charts[std::size_t(triangle)]};
      }
      const std::array<int, 4> p = pixel(image_, x, y);
      if (!nearest) {
        EXPECT_EQ(p[3], 0) << x << "," << y;
        continue;
      }
      ++checked;
      charts_seen.insert(nearest->second);
      agreeing += p[3] == 255 && shaded_chart_colour(p, nearest->second);
    }
  }
  ASSERT_GT(checked, 20);
  EXPECT_GE(charts_seen.size(), 3u);
  // Pixels on an edge between two charts may go either way, by rounding: nearly all agree.
  EXPECT_GE(agreeing, checked * 9 / 10) << agreeing << " of " << checked;
}

}  // namespace
}  // namespace reebdex
