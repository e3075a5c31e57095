#include "support/bent_limb_body.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "support/shape_geometry.h"
#include "support/signed_distances.h"
#include "support/smooth_solid.h"

namespace reebdex::shapes {

namespace {

// body_with_bent_limb's dimensions. The test limb's centreline is parametrised by arc length s
// from the body surface (x = kBodySemiAxes.x, s = 0) to the tip's centre (s = kTestLimbLength - the
// tip radius); it starts inside the body at s = -0.5 so the blend hides its end.
constexpr Vec3 kBodySemiAxes{1.0, 1.1, 1.3};
constexpr double kReferenceRadius = 0.35, kReferenceTips[2] = {2.6, 3.2};
constexpr double kTestLimbLength = 3.0, kElbowLength = 1.0, kLimbBlend = 0.3;
constexpr double kCylinderRadius = 0.35, kTaperBase = 0.55, kTaperTip = 0.15;

double tip_radius(LimbProfile profile) {
  return profile == LimbProfile::cylinder ? kCylinderRadius : kTaperTip;
}

// Radius at arc length s along the test limb's centreline.
double limb_radius(LimbProfile profile, double s) {
  if (profile == LimbProfile::cylinder) return kCylinderRadius;
  const double t = std::clamp(s / (kTestLimbLength - kTaperTip), 0.0, 1.0);
  return kTaperBase + (kTaperTip - kTaperBase) * t;
}

// The test limb's centreline: a straight upper part along +x, a circular elbow arc of arc length
// kElbowLength centred on the limb's middle and turning by `bend` radians towards +z, and a
// straight forearm. Bending this way keeps the arc length, so only the elbow's inner and outer
// sides change length (by -+ radius * bend), as when a real limb bends.
struct BentCenterline {
  double bend = 0, s_elbow = 0, s_forearm = 0;  // the arc spans s in [s_elbow, s_forearm]
  Vec3 elbow_start, elbow_end, forearm_dir;

  explicit BentCenterline(double bend_degrees)
      : bend(bend_degrees * kPi / 180.0),
        s_elbow(0.5 * (kTestLimbLength - kElbowLength)),
        s_forearm(0.5 * (kTestLimbLength + kElbowLength)),
        elbow_start{kBodySemiAxes.x + s_elbow, 0, 0},
        elbow_end(elbow_start + arc_offset(kElbowLength)),
        forearm_dir{std::cos(bend), 0, std::sin(bend)} {}

  // Position on the elbow arc, `t` in [0, kElbowLength] past its start.
  Vec3 arc_offset(double t) const {
    if (std::abs(bend) < 1e-9) return {t, 0, 0};
    const double kappa = bend / kElbowLength, a = kappa * t;
    return {std::sin(a) / kappa, 0, (1 - std::cos(a)) / kappa};
  }

  Vec3 at(double s) const {
    if (s <= s_elbow) return elbow_start + Vec3{s - s_elbow, 0, 0};
    if (s <= s_forearm) return elbow_start + arc_offset(s - s_elbow);
    return elbow_end + forearm_dir * (s - s_forearm);
  }
};

// Distance from p to the segment a + dir * [0, length] (dir unit), and the parameter reached.
std::pair<double, double> segment_distance(Vec3 p, Vec3 a, Vec3 dir, double length) {
  const double t = std::clamp(dot(p - a, dir), 0.0, length);
  return {norm(p - (a + dir * t)), t};
}

// Signed distance (exact for the cylinder, close for the taper) to the test limb: the union of
// the tubes around its three centreline pieces, each with the radius of its closest point.
double bent_limb_sdf(Vec3 p, const BentCenterline& c, LimbProfile profile) {
  const double s_begin = -0.5, s_end = kTestLimbLength - tip_radius(profile);
  const auto [d_upper, t_upper] =
      segment_distance(p, c.at(s_begin), Vec3{1, 0, 0}, c.s_elbow - s_begin);
  double d = d_upper - limb_radius(profile, s_begin + t_upper);
  const auto [d_fore, t_fore] =
      segment_distance(p, c.elbow_end, c.forearm_dir, s_end - c.s_forearm);
  d = std::min(d, d_fore - limb_radius(profile, c.s_forearm + t_fore));
  double t = 0;  // arc length past the elbow start of the elbow's closest point
  if (std::abs(c.bend) < 1e-9) {
    t = segment_distance(p, c.elbow_start, Vec3{1, 0, 0}, kElbowLength).second;
  } else {
    // Closest point on the arc's circle (centre above the elbow start, in the xz plane), with the
    // angle clamped to the arc: a clamped end is also an end of a straight piece, so the minimum
    // over the pieces stays the distance to the whole centreline.
    const double radius = kElbowLength / c.bend;
    const Vec3 centre = c.elbow_start + Vec3{0, 0, radius};
    t = std::clamp(std::atan2(p.x - centre.x, centre.z - p.z), 0.0, c.bend) * radius;
  }
  return std::min(d, norm(p - c.at(c.s_elbow + t)) - limb_radius(profile, c.s_elbow + t));
}

std::array<Vec3, 2> reference_limb_directions() {
  const double s3 = std::sqrt(3.0) / 2;
  return {Vec3{-0.5, s3, 0}, Vec3{-0.5, -s3, 0}};
}

}  // namespace

std::vector<Vec3> reference_limb_tips() {
  const auto dirs = reference_limb_directions();
  return {dirs[0] * kReferenceTips[0], dirs[1] * kReferenceTips[1]};
}

Vec3 bent_limb_tip(double bend_degrees) {
  const BentCenterline c(bend_degrees);
  return c.at(kTestLimbLength);  // the tip's centre plus the tip radius, along the forearm
}

TriangleMesh body_with_bent_limb(double bend_degrees, LimbProfile profile, int resolution) {
  if (resolution < 4) throw std::invalid_argument("body_with_bent_limb: resolution must be >= 4");
  if (!(bend_degrees >= 0 && bend_degrees <= 120))
    throw std::invalid_argument("body_with_bent_limb: bend must be 0..120 degrees");
  const BentCenterline centerline(bend_degrees);
  const auto dirs = reference_limb_directions();
  const Sdf sdf = [=](Vec3 p) {
    double d = ellipsoid_sdf(p, kBodySemiAxes);
    for (int i = 0; i < 2; ++i)
      d = smooth_min(d,
                     capsule_sdf(p, dirs[i] * 0.5, dirs[i] * (kReferenceTips[i] - kReferenceRadius),
                                 kReferenceRadius),
                     kLimbBlend);
    return smooth_min(d, bent_limb_sdf(p, centerline, profile), kLimbBlend);
  };
  // One voxel grid for every bend and profile: the body, the reference tips and the test limb's
  // centreline at all allowed bends, padded by the largest radius. With the same grid, the body
  // and the reference limbs are voxelised identically whatever the test limb does, so bending
  // changes nothing far from it.
  Vec3 lo = Vec3{} - kBodySemiAxes, hi = kBodySemiAxes;
  auto include = [&](Vec3 q, double pad) {
    lo = {std::min(lo.x, q.x - pad), std::min(lo.y, q.y - pad), std::min(lo.z, q.z - pad)};
    hi = {std::max(hi.x, q.x + pad), std::max(hi.y, q.y + pad), std::max(hi.z, q.z + pad)};
  };
  for (Vec3 tip : reference_limb_tips()) include(tip, 0);
  for (int bend = 0; bend <= 120; bend += 5) {
    const BentCenterline c(bend);
    for (int i = 0; i <= 32; ++i) include(c.at(kTestLimbLength * i / 32), kTaperBase);
  }
  return smooth_solid(sdf, lo, hi, 1.0 / resolution);
}

}  // namespace reebdex::shapes
