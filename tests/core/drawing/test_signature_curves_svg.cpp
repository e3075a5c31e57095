// core/drawing/signature_curves_svg.h: one curve of 64 points per chosen chart, in the chart's
// colour, named with its kind; the λ axis rounded up above the largest value.
#include <gtest/gtest.h>

#include <string>

#include "core/drawing/chart_colour.h"
#include "core/drawing/signature_curves_svg.h"
#include "support/svg_text.h"

namespace reebdex {
namespace {

using testing::count_of;

ShapeSignature three_charts() {
  ShapeSignature s;
  for (int id = 0; id < 3; ++id) {
    ReebChart c;
    c.id = id;
    c.type = id == 1 ? ChartType::annulus : ChartType::disk;
    for (int k = 0; k < kSignatureSamples; ++k) c.signature[k] = float(1 + id) * float(k + 1) / 64;
    s.charts.push_back(c);
  }
  return s;  // λ up to 1, 2 and 3
}

TEST(SignatureCurvesSvg, AllChartsWhenNoneAreChosen) {
  const std::string svg = signature_curves_svg(three_charts(), {}, "three");
  EXPECT_EQ(count_of(svg, "<polyline "), 3);
  EXPECT_NE(svg.find("chart 1 (annulus)"), std::string::npos);
  EXPECT_NE(svg.find("chart 2 (disk)"), std::string::npos);
  EXPECT_NE(svg.find("stroke=\"" + hex_colour(chart_colour(2), 0.8) + "\""), std::string::npos);
  // 64 points per curve: 63 separating spaces in its points attribute.
  const auto at = svg.find("points=\"");
  const auto end = svg.find('"', at + 8);
  EXPECT_EQ(count_of(svg.substr(at, end - at), " "), 63);
  // Largest λ 3: the axis runs to 5 (1, 2 or 5 times a power of ten), its top tick says so.
  EXPECT_NE(svg.find("text-anchor=\"end\">5</text>"), std::string::npos);
}

TEST(SignatureCurvesSvg, OnlyTheChosenCharts) {
  const std::string svg = signature_curves_svg(three_charts(), {0, 2}, "two");
  EXPECT_EQ(count_of(svg, "<polyline "), 2);
  EXPECT_EQ(svg.find("chart 1 (annulus)"), std::string::npos);
  EXPECT_NE(svg.find("chart 0 (disk)"), std::string::npos);
}

// The λ of a canonical chart is 1 everywhere: an axis from 0 to 1, never a flat zero range.
TEST(SignatureCurvesSvg, CanonicalChartsGetAUnitAxis) {
  ShapeSignature s = three_charts();
  s.charts.resize(1);
  s.charts[0].signature.fill(1);
  const std::string svg = signature_curves_svg(s, {}, "flat");
  EXPECT_NE(svg.find("text-anchor=\"end\">1</text>"), std::string::npos);
  EXPECT_EQ(svg.find("text-anchor=\"end\">2</text>"), std::string::npos);
}

}  // namespace
}  // namespace reebdex
