// The boundary of a solid's voxels, repaired into one closed 2-manifold surface: the exact
// topology that the smooth solids (support/smooth_solid.h) start from.
#pragma once

#include <functional>

#include "core/mesh/mesh.h"

namespace reebdex::shapes {

// A solid {p : sdf(p) < 0}: the signed distance, or anything with its sign.
using Sdf = std::function<double(Vec3)>;

// The boundary of the voxels of size h, within [lo, hi], whose centres are inside the solid,
// repaired as VoxelSolid (voxel_solid.cpp) says: one closed 2-manifold, outward oriented.
TriangleMesh voxel_boundary(const Sdf& sdf, Vec3 lo, Vec3 hi, double h);

}  // namespace reebdex::shapes
