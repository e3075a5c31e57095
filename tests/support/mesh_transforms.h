// The same surface moved, scaled or renumbered, for invariance tests.
#pragma once

#include <array>
#include <vector>

#include "core/mesh/mesh.h"

namespace reebdex::shapes {

// p -> scale * rotation * p + translation; rotation is row-major 3x3.
TriangleMesh transformed(const TriangleMesh& mesh, const std::array<double, 9>& rotation,
                         Vec3 translation, double scale);
// Rotation by `angle` radians about `axis` (need not be unit length), row-major.
std::array<double, 9> rotation_matrix(Vec3 axis, double angle);
// The same surface with vertices and triangles randomly permuted and each triangle's corners
// cyclically rotated (orientation kept). Deterministic for a given seed on every platform.
// New vertex permutation: result.positions[perm[i]] == mesh.positions[i], with perm given by
// renumbering_permutation(mesh.vertex_count(), seed).
TriangleMesh renumbered(const TriangleMesh& mesh, unsigned seed);
std::vector<int> renumbering_permutation(int vertex_count, unsigned seed);

}  // namespace reebdex::shapes
