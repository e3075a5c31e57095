// core/drawing/segmentation_svg.h on generated shapes: the view is taken along the thinnest extent,
// every chart is drawn in its colour, pieces are painted far to near, feature points are marked,
// and every point lands on the canvas.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>

#include "core/drawing/segmentation_svg.h"
#include "core/reeb/chart_pieces.h"
#include "core/signatures/shape_signature.h"
#include "support/shapes.h"
#include "support/svg_text.h"

namespace reebdex {
namespace {

using testing::count_of;

// A sphere squashed to 1 x 3 x 2 (x, y, z): seen along x, with y upwards and z to the right.
TEST(SegmentationSvg, LooksAlongTheThinnestExtentWithTheLongestUp) {
  const TriangleMesh ellipsoid =
      shapes::transformed(shapes::icosphere(2), {1, 0, 0, 0, 3, 0, 0, 0, 2}, {0, 0, 0}, 1);
  const SegmentationView view = segmentation_view(ellipsoid);
  EXPECT_EQ(view.forward, 0);
  EXPECT_EQ(view.up, 1);
  EXPECT_EQ(view.right, 2);
}

TEST(SegmentationSvg, EveryChartInItsColourFeaturePointsMarkedPointsOnTheCanvas) {
  const TriangleMesh body = shapes::body_with_limbs(4, 24);
  auto s = compute_shape_signature(body, 0);
  ASSERT_TRUE(s) << s.error().message;
  const std::string svg = segmentation_svg(body, s->f, s->partition, s->feature_points.vertices,
                                           "a <body> & four limbs");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(svg.substr(svg.size() - 6), "</svg>");
  EXPECT_NE(svg.find("a &lt;body&gt; &amp; four limbs"), std::string::npos);

  const auto pieces = chart_pieces(body, s->f, s->partition);
  EXPECT_EQ(count_of(svg, "<polygon "), int(pieces.size()));
  EXPECT_EQ(count_of(svg, "<circle "), int(s->feature_points.vertices.size()));
  std::set<int> drawn;
  const std::regex chart_attribute("data-chart=\"(\\d+)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), chart_attribute);
       it != std::sregex_iterator(); ++it)
    drawn.insert(std::stoi((*it)[1]));
  EXPECT_EQ(drawn.size(), s->charts.size());
  for (const ReebChart& c : s->charts) EXPECT_TRUE(drawn.count(c.id)) << c.id;
  const std::regex number("[ \",](-?\\d+\\.\\d)[ ,\"]");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), number); it != std::sregex_iterator();
       ++it) {
    const double v = std::stod((*it)[1]);
    EXPECT_GE(v, 0);
    EXPECT_LE(v, 600);
  }
}

// Two squares, one behind the other along the view axis: the far one is painted first, so the
// near one covers it; and with the axes in an odd order the viewer is on the other side.
TEST(SegmentationSvg, PaintsTheFarthestPieceFirst) {
  auto square = [](double z, int chart) {
    return ChartPiece{{{0, 0, z}, {1, 0, z}, {1, 1, z}, {0, 1, z}}, chart, chart};
  };
  const std::vector<ChartPiece> pieces = {square(5, 0), square(-3, 1), square(1, 2)};
  // x right, y up: the viewer is at +z (x cross y), so -3 is farthest.
  EXPECT_EQ(painting_order(pieces, {2, 1, 0}), (std::vector<std::size_t>{1, 2, 0}));
  // y right, x up: y cross x is -z, the viewer is at -z, so 5 is farthest.
  EXPECT_EQ(painting_order(pieces, {2, 0, 1}), (std::vector<std::size_t>{0, 2, 1}));
}

}  // namespace
}  // namespace reebdex
