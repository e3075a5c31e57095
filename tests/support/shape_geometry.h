// The small pieces of geometry the shape generators share: pi, unit vectors and the undirected
// edges of a mesh.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numbers>
#include <utility>
#include <vector>

#include "core/mesh/mesh.h"

namespace reebdex::shapes {

inline constexpr double kPi = std::numbers::pi;

inline Vec3 normalized(Vec3 v) {
  const double n = norm(v);
  return n > 0 ? v * (1.0 / n) : v;
}

// The same key for (a, b) and (b, a).
inline std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

// Every undirected edge of the mesh once, as edge keys in increasing order.
inline std::vector<std::uint64_t> unique_edge_keys(const TriangleMesh& mesh) {
  std::vector<std::uint64_t> edges;
  edges.reserve(mesh.triangles.size() * 3);
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) edges.push_back(edge_key(t[k], t[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

}  // namespace reebdex::shapes
