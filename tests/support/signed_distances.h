// Signed distance functions of the smooth solids' parts and their blends.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/mesh/mesh.h"

namespace reebdex::shapes {

// Polynomial smooth minimum / maximum (blend width k).
inline double smooth_min(double a, double b, double k) {
  const double t = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - t * t * k * 0.25;
}
inline double smooth_max(double a, double b, double k) {
  return -smooth_min(-a, -b, k);
}

// The length of the plane vector (x, y).
inline double length2(double x, double y) {
  return std::sqrt(x * x + y * y);
}

inline double capsule_sdf(Vec3 p, Vec3 a, Vec3 b, double r) {
  const Vec3 pa = p - a, ba = b - a;
  const double t = std::clamp(dot(pa, ba) / dot(ba, ba), 0.0, 1.0);
  return norm(pa - ba * t) - r;
}

// Signed distance (approximate outside the sphere case) to an axis-aligned ellipsoid.
inline double ellipsoid_sdf(Vec3 p, Vec3 r) {
  const Vec3 q{p.x / r.x, p.y / r.y, p.z / r.z};
  const Vec3 q2{p.x / (r.x * r.x), p.y / (r.y * r.y), p.z / (r.z * r.z)};
  const double k0 = norm(q), k1 = norm(q2);
  if (k1 == 0) return -std::min({r.x, r.y, r.z});
  return k0 * (k0 - 1.0) / k1;
}

}  // namespace reebdex::shapes
