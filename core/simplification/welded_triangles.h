// A PolygonSoup as one indexed triangle list, the input a simplifier needs: vertices at exactly
// equal positions merged (an STL file repeats every vertex per triangle: unmerged, no edge could
// collapse), polygons split into fans, unreferenced vertices dropped. Cheaper than cleaning, and
// run before it only on meshes that are then simplified.
#pragma once

#include "core/mesh/mesh.h"

namespace reebdex {

// The soup's indices must be valid (as readers and validate_soup guarantee). Faces with fewer
// than 3 corners are left out; merged vertices take the first one's number. Deterministic.
TriangleMesh welded_triangles(const PolygonSoup& soup);

}  // namespace reebdex
