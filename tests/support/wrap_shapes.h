// Soups that cleaning cannot mend and whose wrap has a known answer: overlapping and touching
// pieces, a bow-tie of two boxes on one edge, an open cylinder too short to cap, a sphere with
// faces missing.
#pragma once

#include <vector>

#include "core/mesh/mesh.h"

namespace reebdex::testing {

// Every piece's vertices and triangles in one soup, none merged (pieces overlap or touch).
PolygonSoup soup_of_pieces(const std::vector<TriangleMesh>& pieces);

// Two axis-aligned boxes, [0,2]^3 and [1,3] x [0.5,1.5] x [0.5,1.5], overlapping.
std::vector<TriangleMesh> overlapping_boxes();
// Spheres of radius 1 at x = -2 and x = +2 and a bar of radius 0.3 from x = -2 to 2 between
// them: three pieces, the bar's ends inside the spheres. Extent x in [-3, 3], y, z in [-1, 1].
std::vector<TriangleMesh> dumbbell_pieces();
// The unit cube and the cube [1,2] x [1,2] x [0,1]: they share the edge x = y = 1 exactly, which
// then has four faces once equal vertices are merged.
std::vector<TriangleMesh> bow_tie_boxes();
// The lateral surface of a cylinder around z, both ends open: rings of `segments` vertices.
TriangleMesh open_cylinder(double radius, double length, int rings, int segments);
// An icosphere (4 subdivisions, radius 1) without every 20th triangle: 5 % of its faces, holes
// of one triangle each.
TriangleMesh sphere_missing_faces();

}  // namespace reebdex::testing
