#include "support/primitive_shapes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "support/shape_geometry.h"

namespace reebdex::shapes {

namespace {

// 1-to-4 split of every triangle at its edge midpoints (midpoints appended in order of first
// appearance, so the result is deterministic). `project` maps each new midpoint if given.
TriangleMesh midpoint_subdivide(const TriangleMesh& mesh,
                                const std::function<Vec3(Vec3)>& project = nullptr) {
  TriangleMesh out;
  out.positions = mesh.positions;
  out.triangles.reserve(mesh.triangles.size() * 4);
  std::unordered_map<std::uint64_t, int> midpoint;
  midpoint.reserve(mesh.triangles.size() * 2);
  auto mid = [&](int a, int b) {
    auto [it, inserted] = midpoint.try_emplace(edge_key(a, b), out.vertex_count());
    if (inserted) {
      Vec3 p = lerp(mesh.positions[a], mesh.positions[b], 0.5);
      out.positions.push_back(project ? project(p) : p);
    }
    return it->second;
  };
  for (const Triangle& t : mesh.triangles) {
    const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({ab, t[1], bc});
    out.triangles.push_back({ca, bc, t[2]});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

// Triangulates the strip between two closed rings of vertex indices whose vertices sit at angles
// 2*pi*j/n, merging by angle; triangles are counter-clockwise seen from +z when `inner` is the ring
// of smaller radius and angles increase counter-clockwise.
void stitch_rings(const std::vector<int>& inner, const std::vector<int>& outer,
                  std::vector<Triangle>& out) {
  const int ni = static_cast<int>(inner.size()), no = static_cast<int>(outer.size());
  if (ni == 1) {
    for (int j = 0; j < no; ++j) out.push_back({inner[0], outer[j], outer[(j + 1) % no]});
    return;
  }
  int i = 0, j = 0;
  while (i < ni || j < no) {
    // Advance on the ring whose next vertex comes first in angle (cross-multiplied fractions).
    const bool advance_outer = i == ni || (j < no && static_cast<long long>(j + 1) * ni <=
                                                         static_cast<long long>(i + 1) * no);
    if (advance_outer) {
      out.push_back({inner[i % ni], outer[j], outer[(j + 1) % no]});
      ++j;
    } else {
      out.push_back({inner[i], outer[j % no], inner[(i + 1) % ni]});
      ++i;
    }
  }
}

}  // namespace

TriangleMesh icosphere(int subdivisions, double radius) {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh mesh;
  mesh.positions = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                    {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                    {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (Vec3& p : mesh.positions) p = normalized(p);
  for (int s = 0; s < subdivisions; ++s) mesh = midpoint_subdivide(mesh, normalized);
  for (Vec3& p : mesh.positions) p = p * radius;
  return mesh;
}

TriangleMesh uv_torus(int major_segments, int minor_segments, double major_radius,
                      double minor_radius) {
  TriangleMesh mesh;
  const int n = major_segments, m = minor_segments;
  mesh.positions.reserve(static_cast<std::size_t>(n) * m);
  for (int i = 0; i < n; ++i) {
    const double u = 2 * kPi * i / n;
    for (int j = 0; j < m; ++j) {
      const double v = 2 * kPi * j / m;
      const double rho = major_radius + minor_radius * std::cos(v);
      mesh.positions.push_back({rho * std::cos(u), rho * std::sin(u), minor_radius * std::sin(v)});
    }
  }
  auto id = [m, n](int i, int j) { return (i % n) * m + (j % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      // d/du x d/dv points outward, so (i,j) -> (i+1,j) -> (i+1,j+1) is counter-clockwise.
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

TriangleMesh flat_disk(int rings, int segments_per_ring_base, double radius) {
  TriangleMesh mesh;
  mesh.positions.push_back({0, 0, 0});
  std::vector<int> inner = {0};
  for (int k = 1; k <= rings; ++k) {
    const int count = k * segments_per_ring_base;
    const double r = radius * k / rings;
    std::vector<int> outer;
    for (int j = 0; j < count; ++j) {
      const double a = 2 * kPi * j / count;
      outer.push_back(mesh.vertex_count());
      mesh.positions.push_back({r * std::cos(a), r * std::sin(a), 0});
    }
    stitch_rings(inner, outer, mesh.triangles);
    inner = std::move(outer);
  }
  return mesh;
}

TriangleMesh cone(double radius, double height, int rings, int segments) {
  TriangleMesh mesh;
  mesh.positions.push_back({0, 0, height});
  std::vector<int> inner = {0};
  for (int k = 1; k <= rings; ++k) {
    const int count = std::max(3, static_cast<int>(std::lround(double(k) * segments / rings)));
    const double t = double(k) / rings;
    std::vector<int> outer;
    for (int j = 0; j < count; ++j) {
      const double a = 2 * kPi * j / count;
      outer.push_back(mesh.vertex_count());
      mesh.positions.push_back(
          {radius * t * std::cos(a), radius * t * std::sin(a), height * (1.0 - t)});
    }
    stitch_rings(inner, outer, mesh.triangles);
    inner = std::move(outer);
  }
  return mesh;
}

}  // namespace reebdex::shapes
