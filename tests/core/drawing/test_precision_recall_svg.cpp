// The precision-recall SVG: well-formed enough to open, one polyline per curve with the points
// where the layout says, escaped names.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/drawing/precision_recall_svg.h"
#include "support/svg_text.h"

namespace reebdex {
namespace {

using Curves = std::vector<std::pair<std::string, std::vector<PrecisionRecallPoint>>>;
using Layout = PrecisionRecallSvgLayout;

using testing::count_of;

// The value of attribute `name` in each element whose tag is `tag`, in order.
std::vector<std::string> attributes(const std::string& svg, const std::string& tag,
                                    const std::string& name) {
  std::vector<std::string> out;
  const std::string open = "<" + tag + " ";
  for (std::size_t at = svg.find(open); at != std::string::npos; at = svg.find(open, at + 1)) {
    const std::size_t end = svg.find('>', at);
    const std::size_t key = svg.find(" " + name + "=\"", at);
    if (key == std::string::npos || key > end) {
      out.push_back("");
      continue;
    }
    const std::size_t begin = key + name.size() + 3;
    out.push_back(svg.substr(begin, svg.find('"', begin) - begin));
  }
  return out;
}

std::vector<std::pair<double, double>> parse_points(const std::string& points) {
  std::vector<std::pair<double, double>> out;
  std::istringstream in(points);
  std::string pair;
  while (in >> pair) {
    const std::size_t comma = pair.find(',');
    out.push_back({std::strtod(pair.substr(0, comma).c_str(), nullptr),
                   std::strtod(pair.substr(comma + 1).c_str(), nullptr)});
  }
  return out;
}

// Start and end tags balance, and every '&' starts one of the five predefined entities.
void expect_balanced(const std::string& svg) {
  std::vector<std::string> open;
  for (std::size_t at = svg.find('<'); at != std::string::npos; at = svg.find('<', at + 1)) {
    const std::size_t end = svg.find('>', at);
    ASSERT_NE(end, std::string::npos);
    std::string tag = svg.substr(at + 1, end - at - 1);
    ASSERT_EQ(tag.find('<'), std::string::npos) << "'<' inside a tag at " << at;
    if (tag.back() == '/') continue;  // self-closing
    if (tag[0] == '/') {
      ASSERT_FALSE(open.empty()) << tag;
      EXPECT_EQ(open.back(), tag.substr(1)) << "at " << at;
      open.pop_back();
    } else {
      open.push_back(tag.substr(0, tag.find(' ')));
    }
  }
  EXPECT_TRUE(open.empty());
  for (std::size_t at = svg.find('&'); at != std::string::npos; at = svg.find('&', at + 1)) {
    const std::string rest = svg.substr(at, 6);
    EXPECT_TRUE(rest.starts_with("&amp;") || rest.starts_with("&lt;") || rest.starts_with("&gt;") ||
                rest.starts_with("&quot;") || rest.starts_with("&apos;"))
        << rest;
  }
}

TEST(PrecisionRecallSvg, IsASelfContainedDocumentWithAxesAndTitle) {
  const std::string svg = precision_recall_svg({{"ours", {{0, 1}, {1, 0.5}}}}, "TOSCA");
  EXPECT_TRUE(svg.starts_with("<svg ")) << svg.substr(0, 40);
  EXPECT_TRUE(svg.ends_with("</svg>"));
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  expect_balanced(svg);
  EXPECT_EQ(count_of(svg, "<script"), 0);
  EXPECT_EQ(count_of(svg, "@font-face"), 0);
  EXPECT_EQ(count_of(svg, "href"), 0);
  EXPECT_NE(svg.find(">recall</text>"), std::string::npos);
  EXPECT_NE(svg.find(">precision</text>"), std::string::npos);
  EXPECT_NE(svg.find(">TOSCA</text>"), std::string::npos);
  // Tick labels 0, 0.1, ..., 1 on both axes.
  for (const char* label : {">0<", ">0.1<", ">0.5<", ">0.9<", ">1<"}) {
    EXPECT_EQ(count_of(svg, label), 2) << label;
  }
  // The plot frame is where the layout says.
  EXPECT_NE(svg.find("<rect x=\"70\" y=\"60\" width=\"400\" height=\"380\""), std::string::npos);
}

TEST(PrecisionRecallSvg, OnePolylinePerCurveInDistinctColours) {
  Curves curves;
  for (int c = 0; c < 25; ++c) curves.push_back({"method " + std::to_string(c), {{0, 1}, {1, 0}}});
  const std::string svg = precision_recall_svg(curves, "many");
  EXPECT_EQ(count_of(svg, "<polyline"), 25);
  const std::vector<std::string> strokes = attributes(svg, "polyline", "stroke");
  ASSERT_EQ(strokes.size(), 25u);
  EXPECT_EQ(std::set<std::string>(strokes.begin(), strokes.end()).size(), 25u);
  for (int c = 0; c < 25; ++c) {  // every curve is named in the legend, in its colour
    EXPECT_EQ(count_of(svg, ">method " + std::to_string(c) + "</text>"), 1) << c;
    EXPECT_NE(svg.find("stroke=\"" + strokes[c] + "\" stroke-width=\"2\"/>"), std::string::npos);
  }
  // The document grows to fit the legend: 25 rows of 20 from y = 70.
  const std::vector<std::string> height = attributes(svg, "svg", "height");
  ASSERT_EQ(height.size(), 1u);
  EXPECT_GE(std::strtod(height[0].c_str(), nullptr), 70 + 25 * 20);
  EXPECT_EQ(count_of(precision_recall_svg({}, "none"), "<polyline"), 0);
}

TEST(PrecisionRecallSvg, PointsAreMappedOntoThePlotArea) {
  // recall 0 -> left edge, recall 1 -> right edge; precision 1 -> top, precision 0 -> bottom.
  const std::string svg = precision_recall_svg(
      {{"a", {{0, 1}, {0.5, 0.5}, {1, 0}}}, {"b", {{0.25, 0.75}, {2, -1}}}}, "t");
  const std::vector<std::string> points = attributes(svg, "polyline", "points");
  ASSERT_EQ(points.size(), 2u);
  const auto a = parse_points(points[0]);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_DOUBLE_EQ(a[0].first, Layout::left);                       // 70
  EXPECT_DOUBLE_EQ(a[0].second, Layout::top);                       // 60
  EXPECT_DOUBLE_EQ(a[1].first, Layout::left + Layout::width / 2);   // 270
  EXPECT_DOUBLE_EQ(a[1].second, Layout::top + Layout::height / 2);  // 250
  EXPECT_DOUBLE_EQ(a[2].first, Layout::left + Layout::width);       // 470
  EXPECT_DOUBLE_EQ(a[2].second, Layout::top + Layout::height);      // 440
  const auto b = parse_points(points[1]);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_DOUBLE_EQ(b[0].first, 170);   // 70 + 0.25 * 400
  EXPECT_DOUBLE_EQ(b[0].second, 155);  // 60 + 0.25 * 380
  EXPECT_DOUBLE_EQ(b[1].first, 470);   // recall 2 clamped to 1
  EXPECT_DOUBLE_EQ(b[1].second, 440);  // precision -1 clamped to 0
}

TEST(PrecisionRecallSvg, PrecisionRecallOfAnEvaluationPlotsAsIs) {
  // 21 points from evaluate_retrieval: a perfect set is a horizontal line at the top.
  const std::vector<double> d = {0, 1, 5, 5, 1, 0, 5, 5, 5, 5, 0, 1, 5, 5, 1, 0};
  const Result<RetrievalEvaluation> e = evaluate_retrieval(d, {"A", "A", "B", "B"});
  ASSERT_TRUE(e.ok());
  const std::string svg = precision_recall_svg({{"perfect", e->precision_recall}}, "t");
  const auto p = parse_points(attributes(svg, "polyline", "points").at(0));
  ASSERT_EQ(p.size(), 21u);
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_DOUBLE_EQ(p[k].first, 70 + 20.0 * double(k)) << k;  // recall k/20 -> 70 + 400 k/20
    EXPECT_DOUBLE_EQ(p[k].second, 60) << k;
  }
}

TEST(PrecisionRecallSvg, NamesAndTitleAreEscaped) {
  const std::string svg =
      precision_recall_svg({{"<&>", {{0, 1}}}, {"say \"hi\" & 'bye'", {}}}, "A<B & C>D");
  expect_balanced(svg);
  EXPECT_EQ(svg.find("<&>"), std::string::npos);
  EXPECT_NE(svg.find(">&lt;&amp;&gt;</text>"), std::string::npos);
  EXPECT_NE(svg.find(">say &quot;hi&quot; &amp; &apos;bye&apos;</text>"), std::string::npos);
  EXPECT_EQ(svg.find("A<B"), std::string::npos);
  EXPECT_NE(svg.find(">A&lt;B &amp; C&gt;D</text>"), std::string::npos);
  EXPECT_NE(svg.find("<title>A&lt;B &amp; C&gt;D</title>"), std::string::npos);
  EXPECT_EQ(count_of(svg, "<polyline"), 2);
}

}  // namespace
}  // namespace reebdex
