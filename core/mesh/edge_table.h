// The edge adjacency of a triangle list: for every half-edge the opposite one, the half-edges that
// are alone on their edge (the boundary) and the edges shared by more than two faces.
// Half-edge h = 3 * t + i runs from corner i of triangle t to corner (i + 1) % 3. Edges are
// visited in increasing (lower vertex, higher vertex) order, so nothing depends on hashing and
// everything built on the table is deterministic.
// The adjacency stays valid while the triangles keep their indices and corner order; giving
// vertices new ids (vertex splitting) does not change it.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"

namespace reebdex {

class EdgeTable {
 public:
  // The first edge (in edge order) with more than two faces, and how many such edges there are.
  struct Overshared {
    int a = -1, b = -1, face_count = 0;
    int edges = 0;
  };

  EdgeTable() = default;
  EdgeTable(const std::vector<Triangle>& triangles, int vertex_count) {
    rebuild(triangles, vertex_count);
  }
  // Rebuilds in place, reusing the memory of the previous build (fresh pages are costly).
  void rebuild(const std::vector<Triangle>& triangles, int vertex_count);

  // The other half-edge along the same edge, for an edge with exactly two faces; else -1.
  int opposite(int half_edge) const { return opposite_[half_edge]; }
  int edge_count() const { return edge_count_; }
  // Half-edges alone on their edge, in edge order.
  const std::vector<int>& boundary_half_edges() const { return boundary_; }
  const Overshared& overshared() const { return overshared_; }

 private:
  void add_edge(int a, int b, const std::uint64_t* begin, const std::uint64_t* end);

  std::vector<int> opposite_;
  std::vector<int> boundary_;
  Overshared overshared_;
  int edge_count_ = 0;
  std::vector<int> offsets_, fill_, bucket_;  // scratch
  std::vector<std::uint64_t> sorted_;
};

inline int half_edge_from(const std::vector<Triangle>& triangles, int h) {
  return triangles[h / 3][h % 3];
}
inline int half_edge_to(const std::vector<Triangle>& triangles, int h) {
  return triangles[h / 3][(h % 3 + 1) % 3];
}

}  // namespace reebdex
