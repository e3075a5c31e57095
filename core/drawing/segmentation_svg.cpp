#include "core/drawing/segmentation_svg.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numeric>

#include "core/drawing/chart_colour.h"
#include "core/reeb/chart_pieces.h"

namespace reebdex {
namespace {

constexpr double kCanvas = 600, kMargin = 30;

double axis(Vec3 p, int a) {
  return a == 0 ? p.x : a == 1 ? p.y : p.z;
}

std::string number(double v) {
  char buffer[32];
  const auto [end, ec] =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, 1);
  return std::string(buffer, ec == std::errc() ? end : buffer);
}

std::string xml_text(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (static_cast<unsigned char>(c) >= 0x20)
      out += c;
  }
  return out;
}

std::pair<std::array<double, 3>, std::array<double, 3>> bounding_box(const TriangleMesh& mesh) {
  std::array<double, 3> low{INFINITY, INFINITY, INFINITY}, high{-INFINITY, -INFINITY, -INFINITY};
  for (const Vec3& p : mesh.positions)
    for (int a = 0; a < 3; ++a)
      low[a] = std::min(low[a], axis(p, a)), high[a] = std::max(high[a], axis(p, a));
  return {low, high};
}

// Model coordinates to the picture's: (right, up) scaled into the canvas, y downwards.
struct Projection {
  SegmentationView view;
  double centre_right = 0, centre_up = 0, scale = 1;

  std::pair<double, double> operator()(Vec3 p) const {
    return {kCanvas / 2 + (axis(p, view.right) - centre_right) * scale,
            kCanvas / 2 - (axis(p, view.up) - centre_up) * scale};
  }
};

Projection projection(const TriangleMesh& mesh, SegmentationView view) {
  const auto [low, high] = bounding_box(mesh);
  const double extent =
      std::max({high[view.right] - low[view.right], high[view.up] - low[view.up], 1e-12});
  return {view, (low[view.right] + high[view.right]) / 2, (low[view.up] + high[view.up]) / 2,
          (kCanvas - 2 * kMargin) / extent};
}

}  // namespace

std::vector<std::size_t> painting_order(const std::vector<ChartPiece>& pieces,
                                        SegmentationView view) {
  const bool cyclic = (view.up - view.right + 3) % 3 == 1;  // (right, up, forward) even
  std::vector<double> depth(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    for (const Vec3& c : pieces[i].corners) depth[i] += axis(c, view.forward);
    depth[i] *= (cyclic ? 1 : -1) / double(pieces[i].corners.size());
  }
  std::vector<std::size_t> order(pieces.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return depth[a] < depth[b]; });
  return order;
}

SegmentationView segmentation_view(const TriangleMesh& mesh) {
  const auto [low, high] = bounding_box(mesh);
  const std::array<double, 3> extent{high[0] - low[0], high[1] - low[1], high[2] - low[2]};
  std::array<int, 3> by_extent{0, 1, 2};
  std::stable_sort(by_extent.begin(), by_extent.end(),
                   [&](int a, int b) { return extent[a] < extent[b]; });
  return {by_extent[0], by_extent[2], by_extent[1]};
}

std::string segmentation_svg(const TriangleMesh& mesh, std::span<const double> f,
                             const ChartPartition& partition, std::span<const int> feature_vertices,
                             const std::string& title) {
  const Projection project = projection(mesh, segmentation_view(mesh));
  const std::vector<ChartPiece> pieces = chart_pieces(mesh, f, partition);
  const std::vector<std::size_t> order = painting_order(pieces, project.view);

  const std::string size = number(kCanvas);
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + size + "\" height=\"" +
                    size + "\" viewBox=\"0 0 " + size + " " + size +
                    "\" font-family=\"sans-serif\" font-size=\"14\">\n<title>" + xml_text(title) +
                    "</title>\n<rect width=\"" + size + "\" height=\"" + size +
                    "\" fill=\"white\"/>\n<g stroke-width=\"0.4\" stroke-linejoin=\"round\">\n";
  for (std::size_t i : order) {
    const ChartPiece& piece = pieces[i];
    const Vec3 normal =
        cross(piece.corners[1] - piece.corners[0], piece.corners[2] - piece.corners[0]);
    const double facing =
        norm(normal) > 0 ? std::abs(axis(normal, project.view.forward)) / norm(normal) : 0;
    const std::string colour = hex_colour(chart_colour(piece.chart), 0.35 + 0.65 * facing);
    std::string points;
    for (const Vec3& c : piece.corners) {
      const auto [x, y] = project(c);
      points += number(x) + "," + number(y) + " ";
    }
    points.pop_back();
    svg += "<polygon points=\"" + points + "\" fill=\"" + colour + "\" stroke=\"" + colour +
           "\" data-chart=\"" + std::to_string(piece.chart) + "\"/>\n";
  }
  svg += "</g>\n<g fill=\"white\" stroke=\"black\" stroke-width=\"1\">\n";
  for (int v : feature_vertices) {
    const auto [x, y] = project(mesh.positions[std::size_t(v)]);
    svg += "<circle cx=\"" + number(x) + "\" cy=\"" + number(y) + "\" r=\"4\"/>\n";
  }
  svg += "</g>\n<text x=\"10\" y=\"20\">" + xml_text(title) + "</text>\n</svg>";
  return svg;
}

}  // namespace reebdex
