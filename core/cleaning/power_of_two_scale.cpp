#include "core/cleaning/power_of_two_scale.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace reebdex {

int normalising_exponent(std::span<const Vec3> positions, std::span<const Triangle> triangles) {
  if (triangles.empty()) return 0;
  Vec3 lo = positions[triangles[0][0]], hi = lo;
  for (const Triangle& t : triangles)
    for (int v : t) {
      const Vec3& p = positions[v];
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  // Half sides: hi - lo itself overflows for coordinates near ±DBL_MAX.
  const double half = std::max({hi.x / 2 - lo.x / 2, hi.y / 2 - lo.y / 2, hi.z / 2 - lo.z / 2});
  if (!(half > 0) || !std::isfinite(half)) return 0;
  int exponent = 0;
  std::frexp(half, &exponent);  // half = m × 2^exponent, m in [0.5, 1): the side is m × 2^(e+1)
  return -(exponent + 1);
}

void scale_positions(std::span<Vec3> positions, int exponent) {
  if (exponent == 0) return;
  for (Vec3& p : positions)
    p = {std::ldexp(p.x, exponent), std::ldexp(p.y, exponent), std::ldexp(p.z, exponent)};
}

double saturating_ldexp(double x, int exponent) {
  const double y = std::ldexp(x, exponent);
  if (std::isinf(y) && std::isfinite(x))
    return std::copysign(std::numeric_limits<double>::max(), x);
  if (y == 0 && x != 0) return std::copysign(std::numeric_limits<double>::denorm_min(), x);
  return y;
}

}  // namespace reebdex
