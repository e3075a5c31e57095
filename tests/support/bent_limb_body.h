// A body whose one limb bends at the elbow, for pose tests (support/shapes.h says what every
// generator promises).
#pragma once

#include <vector>

#include "core/mesh/mesh.h"

namespace reebdex::shapes {

// The test limb's profile for body_with_bent_limb: a constant radius of 0.35, or a radius
// tapering linearly from 0.55 where the limb leaves the body to 0.15 at its tip.
enum class LimbProfile { cylinder, tapered };

// Closed genus-0 surface for pose tests: a round body (ellipsoid with semi-axes 1.0, 1.1, 1.3; the
// three limb tips are its only feature points) with two fixed reference limbs (radius 0.35, in
// the xy plane at 120 and 240 degrees from +x, tips 2.6 and 3.2 from the centre, so that no two
// fronts tie; see reference_limb_tips) and one test limb of length 3 that leaves the body along
// +x at x = 1. The test limb's centreline has an elbow at its middle: a circular arc of arc
// length 1.0 turning by bend_degrees (0..120) towards +z (0 = straight along +x, 90 = an L whose
// forearm points along +z), so the tip moves away from the body and the other limbs; the arc
// length, hence the limb's length and its area, do not depend on the bend. Rounded tip. Built
// like body_with_limbs (voxels of size 1 / resolution, exact topology), on one voxel grid for all
// bends, so the body and the reference limbs come out the same whatever the test limb does.
// resolution 16 gives 10982 / 11106 vertices (cylinder, bent 0 / 90), 11038 / 11066 (tapered).
TriangleMesh body_with_bent_limb(double bend_degrees, LimbProfile profile, int resolution);
// Where the test limb's tip (its farthest surface point along the centreline) is, for both
// profiles: (4, 0, 0) when straight.
Vec3 bent_limb_tip(double bend_degrees);
// The tips of body_with_bent_limb's two reference limbs.
std::vector<Vec3> reference_limb_tips();

}  // namespace reebdex::shapes
