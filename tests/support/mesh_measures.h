// Topology and volume of a mesh, computed here independently of core/.
#pragma once

#include "core/mesh/mesh.h"

namespace reebdex::shapes {

// V - E + F, with V = positions.size() and E the number of distinct undirected edges.
int euler_characteristic(const TriangleMesh& mesh);

// Sum over triangles of det(a, b, c) / 6: the enclosed volume for a closed outward-oriented mesh.
double signed_volume(const TriangleMesh& mesh);

}  // namespace reebdex::shapes
