#include "core/drawing/chart_raster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/drawing/chart_colour.h"
#include "core/drawing/segmentation_svg.h"
#include "core/reeb/face_charts.h"

namespace reebdex {
namespace {

double axis(Vec3 p, int a) {
  return a == 0 ? p.x : a == 1 ? p.y : p.z;
}

// A corner in pixels (x right, y down) with its nearness to the viewer (larger: nearer).
struct PixelPoint {
  double x = 0, y = 0, near = 0;
};

struct PixelProjection {
  SegmentationView view;
  double centre_right = 0, centre_up = 0, scale = 1, half = 0, toward = 1;

  PixelPoint operator()(Vec3 p) const {
    return {half + (axis(p, view.right) - centre_right) * scale,
            half - (axis(p, view.up) - centre_up) * scale, toward * axis(p, view.forward)};
  }
};

PixelProjection pixel_projection(const TriangleMesh& mesh, int size) {
  const SegmentationView view = segmentation_view(mesh);
  std::array<double, 3> low{INFINITY, INFINITY, INFINITY}, high{-INFINITY, -INFINITY, -INFINITY};
  for (const Vec3& p : mesh.positions)
    for (int a = 0; a < 3; ++a)
      low[a] = std::min(low[a], axis(p, a)), high[a] = std::max(high[a], axis(p, a));
  const double extent =
      std::max({high[view.right] - low[view.right], high[view.up] - low[view.up], 1e-12});
  // The viewer sits on the side of right x up (segmentation_svg's painting_order): nearer is
  // larger along forward when (right, up, forward) is an even permutation, smaller otherwise.
  const bool cyclic = (view.up - view.right + 3) % 3 == 1;
  return {view,
          (low[view.right] + high[view.right]) / 2,
          (low[view.up] + high[view.up]) / 2,
          size * (1 - 2.0 / 16) / extent,
          size / 2.0,
          cyclic ? 1.0 : -1.0};
}

// Fills one triangle where it is nearer than what the depth buffer holds (pixel centres inside,
// edges shared by two triangles drawn once by the top-left rule's half-open comparison).
void fill_triangle(RgbaImage& image, std::vector<double>& depth, PixelPoint a, PixelPoint b,
                   PixelPoint c, std::array<std::uint8_t, 4> colour) {
  const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (area == 0 || !std::isfinite(area)) return;
  const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}))));
  const int x1 = std::min(image.width - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
  const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}))));
  const int y1 = std::min(image.height - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const double wa = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) / area;
      const double wb = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) / area;
      const double wc = 1 - wa - wb;
      if (wa < 0 || wb < 0 || wc < 0) continue;
      const double near = wa * a.near + wb * b.near + wc * c.near;
      const std::size_t at = std::size_t(y) * std::size_t(image.width) + std::size_t(x);
      if (near <= depth[at]) continue;
      depth[at] = near;
      std::copy(colour.begin(), colour.end(), image.pixels.begin() + std::ptrdiff_t(4 * at));
    }
  }
}

std::array<std::uint8_t, 4> shaded_colour(Vec3 a, Vec3 b, Vec3 c, int chart, int forward) {
  const Vec3 normal = cross(b - a, c - a);
  const double facing = norm(normal) > 0 ? std::abs(axis(normal, forward)) / norm(normal) : 0;
  const double shade = 0.35 + 0.65 * facing;
  const std::array<int, 3> rgb = chart_colour(chart);
  return {std::uint8_t(std::lround(rgb[0] * shade)), std::uint8_t(std::lround(rgb[1] * shade)),
          std::uint8_t(std::lround(rgb[2] * shade)), 255};
}

}  // namespace

RgbaImage chart_raster(const TriangleMesh& mesh, std::span<const double> f,
                       const ChartPartition& partition, int size) {
  RgbaImage image{size, size, std::vector<std::uint8_t>(std::size_t(4 * size * size), 0)};
  if (mesh.positions.empty() || size <= 0) return image;
  const PixelProjection project = pixel_projection(mesh, size);
  std::vector<double> depth(std::size_t(size * size), -std::numeric_limits<double>::infinity());
  const std::vector<int> charts = face_charts(mesh, f, partition);
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const auto& [i, j, k] = mesh.triangles[std::size_t(t)];
    const Vec3 a = mesh.positions[std::size_t(i)], b = mesh.positions[std::size_t(j)],
               c = mesh.positions[std::size_t(k)];
    fill_triangle(image, depth, project(a), project(b), project(c),
                  shaded_colour(a, b, c, charts[std::size_t(t)], project.view.forward));
  }
  return image;
}

}  // namespace reebdex
