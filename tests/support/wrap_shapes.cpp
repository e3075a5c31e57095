#include "support/wrap_shapes.h"

#include <cmath>
#include <numbers>

#include "support/grid_box.h"
#include "support/primitive_shapes.h"
#include "support/tube_shapes.h"

namespace reebdex::testing {

PolygonSoup soup_of_pieces(const std::vector<TriangleMesh>& pieces) {
  PolygonSoup soup;
  for (const TriangleMesh& piece : pieces) {
    const std::int64_t base = std::int64_t(soup.positions.size());
    soup.positions.insert(soup.positions.end(), piece.positions.begin(), piece.positions.end());
    for (const Triangle& t : piece.triangles)
      soup.faces.push_back({base + t[0], base + t[1], base + t[2]});
  }
  return soup;
}

std::vector<TriangleMesh> overlapping_boxes() {
  return {shapes::grid_box({0, 1, 2}, {0, 1, 2}, {0, 1, 2}),
          shapes::grid_box({1, 2, 3}, {0.5, 1.5}, {0.5, 1.5})};
}

std::vector<TriangleMesh> dumbbell_pieces() {
  std::vector<TriangleMesh> pieces(2, shapes::icosphere(3));
  for (Vec3& p : pieces[0].positions) p.x -= 2;
  for (Vec3& p : pieces[1].positions) p.x += 2;
  pieces.push_back(shapes::tube({{-2, 0, 0}, {0, 0, 0}, {2, 0, 0}}, {0.3, 0.3, 0.3}, 16, 4));
  return pieces;
}

std::vector<TriangleMesh> bow_tie_boxes() {
  return {shapes::grid_box({0, 1}, {0, 1}, {0, 1}), shapes::grid_box({1, 2}, {1, 2}, {0, 1})};
}

TriangleMesh open_cylinder(double radius, double length, int rings, int segments) {
  TriangleMesh mesh;
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * std::numbers::pi * s / segments;
      mesh.positions.push_back(
          {radius * std::cos(a), radius * std::sin(a), length * r / (rings - 1)});
    }
  for (int r = 0; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const int a = r * segments + s, b = r * segments + (s + 1) % segments;
      mesh.triangles.push_back({a, b, b + segments});
      mesh.triangles.push_back({a, b + segments, a + segments});
    }
  return mesh;
}

TriangleMesh sphere_missing_faces() {
  TriangleMesh sphere = shapes::icosphere(4);
  std::vector<Triangle> kept;
  for (std::size_t t = 0; t < sphere.triangles.size(); ++t)
    if (t % 20 != 7) kept.push_back(sphere.triangles[t]);
  sphere.triangles = std::move(kept);
  return sphere;
}

}  // namespace reebdex::testing
