// A pose of a surface that does not depend on how it was placed: the continuous principal axes
// of Vranić and Saupe (the covariance integrated over the surface, not over its vertices, so that
// a finer tessellation of one part does not pull the axes towards it).
#pragma once

#include <array>

#include "core/base/result.h"
#include "core/mesh/mesh.h"

namespace reebdex {

struct PrincipalFrame {
  Vec3 centre;               // the surface's centroid (area-weighted)
  std::array<Vec3, 3> axes;  // unit, orthogonal, right-handed; by decreasing variance
  std::array<double, 3> variances{};
  double mean_radius = 0;  // the surface's mean distance to its centre
};

// Fails with "rigid_descriptor_failed" when the surface has no area or its coordinates are not
// finite. Any triangles will do: soups, open surfaces, several pieces.
Result<PrincipalFrame> principal_frame(const TriangleMesh& mesh);

// `p` in the frame: its coordinates along the three axes, divided by the mean radius.
Vec3 frame_coordinates(const PrincipalFrame& frame, Vec3 p);

}  // namespace reebdex
