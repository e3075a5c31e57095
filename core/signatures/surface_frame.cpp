#include "core/signatures/surface_frame.h"

#include <cmath>

namespace reebdex {

std::optional<SurfaceFrame> surface_frame(const TriangleMesh& mesh) {
  double area = 0;
  Vec3 moment{};
  for (const Triangle& t : mesh.triangles) {
    const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    const double da = triangle_area(a, b, c);
    if (!(da > 0) || !std::isfinite(da)) continue;
    area += da;
    moment = moment + (a + b + c) * (da / 3);
  }
  if (!(area > 0) || !std::isfinite(area)) return std::nullopt;
  SurfaceFrame frame;
  frame.area = area;
  frame.centroid = moment * (1 / area);
  // Over a triangle abc (relative to the centroid) the mean of |p|^2 is
  // (|a|^2 + |b|^2 + |c|^2 + a.b + b.c + c.a) / 6.
  double second = 0;
  for (const Triangle& t : mesh.triangles) {
    const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    const double da = triangle_area(a, b, c);
    if (!(da > 0) || !std::isfinite(da)) continue;
    const Vec3 p = a - frame.centroid, q = b - frame.centroid, r = c - frame.centroid;
    second += da * (dot(p, p) + dot(q, q) + dot(r, r) + dot(p, q) + dot(q, r) + dot(r, p)) / 6;
  }
  frame.rms_radius = std::sqrt(second / area);
  if (!(frame.rms_radius > 0) || !std::isfinite(frame.rms_radius)) return std::nullopt;
  return frame;
}

}  // namespace reebdex
