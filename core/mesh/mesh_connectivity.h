// Adjacency of a closed, oriented triangle 2-manifold, computed once and shared by the stages that
// walk the surface: the cyclic link of every vertex (for critical points) and the triangle across
// every edge (for following level curves).
#pragma once

#include <span>
#include <vector>

#include "core/base/result.h"
#include "core/mesh/mesh.h"

namespace reebdex {

class MeshConnectivity {
 public:
  // Fails with "mesh_not_manifold" when some vertex link is not one cycle (input not closed or
  // not a manifold); clean_mesh guarantees it is.
  static Result<MeshConnectivity> build(const TriangleMesh& mesh);

  // Neighbours of v in cyclic (counter-clockwise) order: ring(v)[i] and ring(v)[i+1] span
  // triangles_around(v)[i].
  std::span<const int> ring(int v) const {
    return {ring_.data() + offsets_[v], ring_.data() + offsets_[v + 1]};
  }
  std::span<const int> triangles_around(int v) const {
    return {ring_triangles_.data() + offsets_[v], ring_triangles_.data() + offsets_[v + 1]};
  }
  // Triangle across the edge from corner i to corner i+1 of triangle t.
  int neighbour(int t, int i) const { return neighbours_[3 * t + i]; }

 private:
  std::vector<int> offsets_;
  std::vector<int> ring_;
  std::vector<int> ring_triangles_;
  std::vector<int> neighbours_;
};

}  // namespace reebdex
