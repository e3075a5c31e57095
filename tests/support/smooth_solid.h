// A smooth closed surface with exact topology, from a signed distance function: the generator
// behind genus_surface, body_with_limbs and body_with_bent_limb.
#pragma once

#include "core/mesh/mesh.h"
#include "support/voxel_solid.h"

namespace reebdex::shapes {

// Smooth solid {sdf < 0} as a closed manifold mesh: the boundary of its voxels of size h
// (repaired to be a manifold, so the topology is exact), Taubin-smoothed to remove the staircase,
// then alternately relaxed (umbrella step, which evens out the triangles) and projected back onto
// the zero set of sdf. Only positions move; the connectivity is the voxel boundary's.
TriangleMesh smooth_solid(const Sdf& sdf, Vec3 lo, Vec3 hi, double h);

}  // namespace reebdex::shapes
