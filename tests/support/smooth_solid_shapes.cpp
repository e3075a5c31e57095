#include "support/smooth_solid_shapes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "support/signed_distances.h"
#include "support/smooth_solid.h"

namespace reebdex::shapes {

TriangleMesh genus_surface(int genus, int resolution) {
  if (genus < 0 || genus > 4) throw std::invalid_argument("genus_surface: genus must be 0..4");
  if (resolution < 4) throw std::invalid_argument("genus_surface: resolution must be >= 4");
  constexpr double kSpacing = 2.2, kHalfWidth = 1.2, kHalfThickness = 0.5, kHoleRadius = 0.5;
  constexpr double kEdgeRound = 0.3, kRimBlend = 0.3;
  // Stadium half segment: genus 0 and 1 use the slab of genus 2 (so that all have a few thousand
  // vertices), with no hole or one hole in the middle.
  const double a = 0.5 * kSpacing * std::max(genus - 1, 1);
  std::vector<double> holes;
  for (int i = 0; i < genus; ++i) holes.push_back((i - 0.5 * (genus - 1)) * kSpacing);
  const Sdf sdf = [=](Vec3 p) {
    // Rounded extrusion of a stadium (points within kHalfWidth of the segment [-a, a] x {0}).
    const double d2 = length2(std::max(std::abs(p.x) - a, 0.0), p.y) - kHalfWidth;
    const double wx = d2 + kEdgeRound, wy = std::abs(p.z) - kHalfThickness + kEdgeRound;
    double d = length2(std::max(wx, 0.0), std::max(wy, 0.0)) + std::min(std::max(wx, wy), 0.0) -
               kEdgeRound;
    for (double hx : holes) d = smooth_max(d, kHoleRadius - length2(p.x - hx, p.y), kRimBlend);
    return d;
  };
  const Vec3 hi{a + kHalfWidth, kHalfWidth, kHalfThickness};
  return smooth_solid(sdf, Vec3{} - hi, hi, 1.0 / resolution);
}

std::vector<Vec3> limb_directions(int limbs) {
  const double s3 = std::sqrt(3.0) / 2;
  switch (limbs) {
    case 0:
      return {};
    case 1:
      return {{1, 0, 0}};
    case 2:
      return {{1, 0, 0}, {-1, 0, 0}};
    case 3:
      return {{1, 0, 0}, {-0.5, s3, 0}, {-0.5, -s3, 0}};
    case 4: {
      const double c = 1 / std::sqrt(3.0);
      return {{c, c, c}, {c, -c, -c}, {-c, c, -c}, {-c, -c, c}};
    }
    case 5:
      return {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-0.5, s3, 0}, {-0.5, -s3, 0}};
    case 6:
      return {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    default:
      throw std::invalid_argument("limb_directions: limbs must be 0..6");
  }
}

TriangleMesh body_with_limbs(int limbs, int resolution) {
  if (resolution < 4) throw std::invalid_argument("body_with_limbs: resolution must be >= 4");
  const std::vector<Vec3> dirs = limb_directions(limbs);
  constexpr double kLimbRadius = 0.35, kTip = 2.8, kBlend = 0.3;
  const Vec3 body = limbs < 2 ? Vec3{1.4, 1.0, 0.85} : Vec3{1, 1, 1};
  const Sdf sdf = [=](Vec3 p) {
    double d = ellipsoid_sdf(p, body);
    for (Vec3 dir : dirs)
      d = smooth_min(d, capsule_sdf(p, dir * 0.5, dir * (kTip - kLimbRadius), kLimbRadius), kBlend);
    return d;
  };
  Vec3 hi = body, lo = Vec3{} - body;
  for (Vec3 dir : dirs) {
    const Vec3 t = dir * kTip;
    hi = {std::max(hi.x, t.x + kLimbRadius), std::max(hi.y, t.y + kLimbRadius),
          std::max(hi.z, t.z + kLimbRadius)};
    lo = {std::min(lo.x, t.x - kLimbRadius), std::min(lo.y, t.y - kLimbRadius),
          std::min(lo.z, t.z - kLimbRadius)};
  }
  return smooth_solid(sdf, lo, hi, 1.0 / resolution);
}

}  // namespace reebdex::shapes
