#include "core/simplification/welded_triangles.h"

#include <vector>

#include "core/base/index_deduplicator.h"
#include "core/mesh/position_hash.h"

namespace reebdex {

TriangleMesh welded_triangles(const PolygonSoup& soup) {
  const std::vector<Vec3>& p = soup.positions;
  const int n = static_cast<int>(p.size());
  std::vector<int> new_index(n, -1);
  for (const auto& face : soup.faces)
    if (face.size() >= 3)
      for (std::int64_t v : face) new_index[v] = 0;
  IndexDeduplicator first_at(
      n, [&](int v) { return position_hash(p[v]); },
      [&](int a, int b) { return same_position(p[a], p[b]); });
  TriangleMesh mesh;
  for (int v = 0; v < n; ++v) {
    if (new_index[v] < 0) continue;
    const int first = first_at.find_or_insert(v);
    if (first == v) {
      new_index[v] = mesh.vertex_count();
      mesh.positions.push_back(p[v]);
    } else {
      new_index[v] = new_index[first];
    }
  }
  std::size_t triangles = 0;
  for (const auto& face : soup.faces) triangles += face.size() >= 3 ? face.size() - 2 : 0;
  mesh.triangles.reserve(triangles);
  for (const auto& face : soup.faces)
    for (std::size_t i = 1; i + 1 < face.size(); ++i)
      mesh.triangles.push_back({new_index[face[0]], new_index[face[i]], new_index[face[i + 1]]});
  return mesh;
}

}  // namespace reebdex
