// The two mesh shapes core works with: a PolygonSoup exactly as a file described it (indices not
// yet validated), and a TriangleMesh that cleaning has made a closed, oriented 2-manifold.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/mesh/repair.h"

namespace reebdex {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

inline Vec3 operator+(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3 operator-(Vec3 a, Vec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 operator*(Vec3 a, double s) {
  return {a.x * s, a.y * s, a.z * s};
}
inline Vec3 operator*(double s, Vec3 a) {
  return a * s;
}
inline double dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(Vec3 a) {
  return std::sqrt(dot(a, a));
}
inline Vec3 lerp(Vec3 a, Vec3 b, double t) {
  return a + (b - a) * t;
}

inline double triangle_area(Vec3 a, Vec3 b, Vec3 c) {
  return 0.5 * norm(cross(b - a, c - a));
}

using Triangle = std::array<int, 3>;

// As read from a file: polygons of any size, indices as written (may be out of range).
struct PolygonSoup {
  std::vector<Vec3> positions;
  std::vector<std::vector<std::int64_t>> faces;
  // What the reader left out or changed (points and lines it ignored, say); cleaning reports
  // them first among the mesh's repairs.
  std::vector<Repair> reading_repairs;
};

// Closed, consistently oriented triangle 2-manifold (after clean_mesh), or any triangle mesh
// built by tests.
struct TriangleMesh {
  std::vector<Vec3> positions;
  std::vector<Triangle> triangles;

  int vertex_count() const { return static_cast<int>(positions.size()); }
  int triangle_count() const { return static_cast<int>(triangles.size()); }
};

double surface_area(const TriangleMesh& mesh);

// The mesh as a soup of its triangles, for a stage whose output is cleaned like a file's (a
// simplification, a wrap). Takes the positions; the mesh is left empty.
PolygonSoup polygon_soup(TriangleMesh&& mesh);

}  // namespace reebdex
