#include "support/tube_shapes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "support/shape_geometry.h"

namespace reebdex::shapes {

TriangleMesh tube(const std::vector<Vec3>& centerline, const std::vector<double>& radii,
                  int segments, int cap_rings) {
  const int n = static_cast<int>(centerline.size());
  if (n < 2 || radii.size() != centerline.size() || segments < 3 || cap_rings < 1)
    throw std::invalid_argument("tube: need >= 2 points, one radius each, >= 3 segments");
  std::vector<Vec3> tangent(n);
  for (int i = 0; i < n; ++i)
    tangent[i] = normalized(centerline[std::min(i + 1, n - 1)] - centerline[std::max(i - 1, 0)]);
  // Initial normal: any unit vector orthogonal to the first tangent.
  std::vector<Vec3> normal(n);
  {
    const Vec3 t = tangent[0];
    const Vec3 helper = std::abs(t.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
    normal[0] = normalized(cross(cross(t, helper), t));
  }
  // Rotation-minimising frames by double reflection (Wang, Juettler, Zheng, Liu 2008).
  for (int i = 0; i + 1 < n; ++i) {
    const Vec3 v1 = centerline[i + 1] - centerline[i];
    const double c1 = dot(v1, v1);
    const Vec3 rl = normal[i] - v1 * (2 / c1 * dot(v1, normal[i]));
    const Vec3 tl = tangent[i] - v1 * (2 / c1 * dot(v1, tangent[i]));
    const Vec3 v2 = tangent[i + 1] - tl;
    const double c2 = dot(v2, v2);
    Vec3 r = c2 > 1e-300 ? rl - v2 * (2 / c2 * dot(v2, rl)) : rl;
    // Re-orthonormalise against round-off.
    r = normalized(r - tangent[i + 1] * dot(r, tangent[i + 1]));
    normal[i + 1] = r;
  }
  TriangleMesh mesh;
  auto ring = [&](Vec3 centre, Vec3 t, Vec3 r, double radius) {
    const Vec3 s = cross(t, r);  // (r, s, t) right-handed
    const int first = mesh.vertex_count();
    for (int j = 0; j < segments; ++j) {
      const double a = 2 * kPi * j / segments;
      mesh.positions.push_back(centre + (r * std::cos(a) + s * std::sin(a)) * radius);
    }
    return first;
  };
  // Quad strip between rings `a` and `b`, where b lies further along +t than a.
  auto strip = [&](int a, int b) {
    for (int j = 0; j < segments; ++j) {
      const int j1 = (j + 1) % segments;
      mesh.triangles.push_back({a + j, a + j1, b + j1});
      mesh.triangles.push_back({a + j, b + j1, b + j});
    }
  };
  std::vector<int> rings(n);
  for (int i = 0; i < n; ++i) rings[i] = ring(centerline[i], tangent[i], normal[i], radii[i]);
  for (int i = 0; i + 1 < n; ++i) strip(rings[i], rings[i + 1]);
  // Start cap: latitude rings going backwards along -t, then the pole.
  {
    const Vec3 c = centerline[0], t = tangent[0], r = normal[0];
    const double rad = radii[0];
    int prev = rings[0];
    for (int m = 1; m < cap_rings; ++m) {
      const double phi = 0.5 * kPi * m / cap_rings;
      const int cur = ring(c - t * (rad * std::sin(phi)), t, r, rad * std::cos(phi));
      strip(cur, prev);
      prev = cur;
    }
    const int pole = mesh.vertex_count();
    mesh.positions.push_back(c - t * rad);
    for (int j = 0; j < segments; ++j)
      mesh.triangles.push_back({pole, prev + (j + 1) % segments, prev + j});
  }
  // End cap.
  {
    const Vec3 c = centerline[n - 1], t = tangent[n - 1], r = normal[n - 1];
    const double rad = radii[n - 1];
    int prev = rings[n - 1];
    for (int m = 1; m < cap_rings; ++m) {
      const double phi = 0.5 * kPi * m / cap_rings;
      const int cur = ring(c + t * (rad * std::sin(phi)), t, r, rad * std::cos(phi));
      strip(prev, cur);
      prev = cur;
    }
    const int pole = mesh.vertex_count();
    mesh.positions.push_back(c + t * rad);
    for (int j = 0; j < segments; ++j)
      mesh.triangles.push_back({prev + j, prev + (j + 1) % segments, pole});
  }
  return mesh;
}

namespace {

// Centreline of arc length 5 sampled uniformly, with ring spacing about equal to the spacing
// around a tube of radius 0.5 with `segments` segments.
int limb_samples(int segments) {
  const double spacing = 2 * kPi * 0.5 / segments;
  return static_cast<int>(std::ceil(5.0 / spacing)) + 1;
}

}  // namespace

TriangleMesh limb(double bend_degrees, int resolution) {
  if (resolution < 8) throw std::invalid_argument("limb: resolution must be >= 8");
  constexpr double kLength = 5.0, kRadius = 0.5;
  const double s1 = kLength / 3, s2 = 2 * kLength / 3;
  const double bend = bend_degrees * kPi / 180.0;
  const double kappa = bend / (s2 - s1);
  auto arc_point = [&](double s) -> Vec3 {  // position on the arc part, s in [0, s2 - s1]
    if (std::abs(kappa) < 1e-12) return {s, 0, 0};
    const double a = kappa * s;
    return {std::sin(a) / kappa, (1 - std::cos(a)) / kappa, 0};
  };
  const Vec3 p1{s1, 0, 0};
  const Vec3 p2 = p1 + arc_point(s2 - s1);
  const Vec3 dir2{std::cos(bend), std::sin(bend), 0};
  const int n = limb_samples(resolution);
  std::vector<Vec3> centerline;
  for (int i = 0; i < n; ++i) {
    const double s = kLength * i / (n - 1);
    if (s <= s1)
      centerline.push_back({s, 0, 0});
    else if (s <= s2)
      centerline.push_back(p1 + arc_point(s - s1));
    else
      centerline.push_back(p2 + dir2 * (s - s2));
  }
  return tube(centerline, std::vector<double>(n, kRadius), resolution, std::max(2, resolution / 4));
}

TriangleMesh tapered_limb(int resolution) {
  if (resolution < 8) throw std::invalid_argument("tapered_limb: resolution must be >= 8");
  // Radius r(s) = 1 - 0.16 s over s in [0, 5]. Rings are spaced like the vertices around them
  // (ds = 2 pi r / resolution), i.e. uniformly in log r: r = 5^-u, s = (1 - r) / 0.16, u in [0, 1].
  const double total = std::log(5.0) / 0.16;  // integral of ds / r
  const int n = static_cast<int>(std::ceil(resolution * total / (2 * kPi))) + 1;
  std::vector<Vec3> centerline;
  std::vector<double> radii;
  for (int i = 0; i < n; ++i) {
    const double r = std::pow(5.0, -double(i) / (n - 1));
    centerline.push_back({(1 - r) / 0.16, 0, 0});
    radii.push_back(r);
  }
  return tube(centerline, radii, resolution, std::max(2, resolution / 4));
}

}  // namespace reebdex::shapes
