// Capsules around a centreline: the general tube, a limb that bends, a tapered limb
// (support/shapes.h says what every generator promises).
#pragma once

#include <vector>

#include "core/mesh/mesh.h"

namespace reebdex::shapes {

// Closed capsule around a polyline centreline (at least 2 points, consecutive points distinct):
// a ring of `segments` vertices around each centreline point i at radius radii[i] (one radius per
// point), in a rotation-minimising frame (double reflection) so the tube does not twist, closed by
// hemispherical caps of radius radii.front() and radii.back() (cap_rings >= 1 steps of latitude
// each: cap_rings - 1 rings and a pole). Vertex order: the centreline rings (ring i is vertices
// i * segments ..), the start cap's rings, the start pole, the end cap's rings, the end pole (the
// last vertex). Vertices: centreline.size() * segments + 2 * ((cap_rings - 1) * segments + 1).
TriangleMesh tube(const std::vector<Vec3>& centerline, const std::vector<double>& radii,
                  int segments, int cap_rings);

// A capsule of total length 6 when straight (centreline of arc length 5 plus two caps) and radius
// 0.5 whose middle third of the centreline is bent into a circular arc turning by bend_degrees
// in the xy plane (0 = straight along +x from the origin, 90 = an L ending along +y).
// resolution = segments around (>= 8); the vertex count and the centreline arc length do not
// depend on the bend. Vertices: 530 at resolution 16, 2114 at 32, 4802 at 48, 8514 at 64.
TriangleMesh limb(double bend_degrees, int resolution);

// A clearly different shape of similar length: a straight tube along +x whose radius tapers from
// 1.0 to 0.2 over a centreline of length 5 (total length 6.2 with the caps), rings spaced like
// the vertices around them. About the same vertex count as limb at the same resolution (equal at
// 16, 32, 48, 64).
TriangleMesh tapered_limb(int resolution);

}  // namespace reebdex::shapes
