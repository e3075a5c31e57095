// Where a surface is and how large, from its area alone (no closed volume needed, so soups, open
// meshes and many parts all have one): the area-weighted centroid and the root mean square
// distance of the surface to it. Both follow the surface when it is moved or scaled, so a
// descriptor taken in this frame is invariant to translation and scale.
#pragma once

#include <optional>

#include "core/mesh/mesh.h"

namespace reebdex {

struct SurfaceFrame {
  Vec3 centroid;
  double rms_radius = 0;  // sqrt(integral |p - centroid|^2 dA / area)
  double area = 0;
};

// Exact for the triangles' union (the second moment of a triangle is a closed form). Triangles
// of zero or non-finite area are left out; nullopt when none is left or the radius is not
// positive and finite (every point at one place). Indices must be in range.
std::optional<SurfaceFrame> surface_frame(const TriangleMesh& mesh);

}  // namespace reebdex
