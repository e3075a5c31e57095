// Smooth closed surfaces of known genus and known feature points: a slab with holes, a body with
// limbs (support/shapes.h says what every generator promises).
#pragma once

#include <vector>

#include "core/mesh/mesh.h"

namespace reebdex::shapes {

// Smooth closed surface of genus 0..4: a rounded slab (1 thick, 2.4 wide, 2.2 * max(genus, 2) +
// 2.4 long along x, centred at the origin) with `genus` round holes (radius 0.5, 2.2 apart along
// x) through it along z. Built as the boundary of the solid's voxels of size 1 / resolution
// (repaired so that no two voxels meet only along an edge or at a corner), Taubin-smoothed, then
// relaxed and projected onto the smooth implicit surface; connectivity is the voxel boundary's,
// so the topology is exact: euler_characteristic = 2 - 2 * genus. Vertex count grows as
// resolution^2: resolution 10 gives 3338, 3592, 3846, 5596, 7346 vertices for genus 0..4.
TriangleMesh genus_surface(int genus, int resolution);

// Closed genus-0 surface: a round body (unit sphere; for limbs < 2 an ellipsoid with semi-axes
// 1.4, 1.0, 0.85 so its extremes along x are well defined) with `limbs` (0..6) cylindrical limbs of
// radius 0.35 ending in hemispherical tips 2.8 from the centre, smoothly blended into the body.
// Limb directions: 1: +x; 2: +-x; 3: 120 degrees apart in the xy plane (first +x); 4: tetrahedron;
// 5: +-z and three at 120 degrees in the xy plane; 6: +-x, +-y, +-z. See limb_directions.
// Built like genus_surface (voxels of size 1 / resolution, exact topology). resolution 12 gives
// 3118, 3692, 4082, 4986, 5618, 6438, 6866 vertices for 0..6 limbs.
TriangleMesh body_with_limbs(int limbs, int resolution);
// The unit limb directions used by body_with_limbs (limb tips are at 2.8 times these).
std::vector<Vec3> limb_directions(int limbs);

}  // namespace reebdex::shapes
