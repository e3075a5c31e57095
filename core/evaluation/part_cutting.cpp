#include "core/evaluation/part_cutting.h"

#include <map>
#include <vector>

namespace reebdex {
namespace {

// Triangles within the radius, each with the others it shares an edge with among them.
std::vector<std::vector<int>> neighbours_within(const TriangleMesh& mesh,
                                                const std::vector<char>& inside) {
  std::map<std::pair<int, int>, std::vector<int>> by_edge;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    if (!inside[std::size_t(t)]) continue;
    const Triangle& tri = mesh.triangles[std::size_t(t)];
    for (int e = 0; e < 3; ++e) {
      const int a = tri[std::size_t(e)], b = tri[std::size_t((e + 1) % 3)];
      by_edge[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  }
  std::vector<std::vector<int>> neighbours(mesh.triangles.size());
  for (const auto& [edge, triangles] : by_edge)
    for (int t : triangles)
      for (int u : triangles)
        if (u != t) neighbours[std::size_t(t)].push_back(u);
  return neighbours;
}

}  // namespace

TriangleMesh cut_part(const TriangleMesh& mesh, std::span<const double> distance, int centre,
                      double radius) {
  std::vector<char> inside(mesh.triangles.size(), 0);
  std::vector<int> seeds;  // the triangles around centre that qualify
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const Triangle& tri = mesh.triangles[std::size_t(t)];
    bool within = true, at_centre = false;
    for (int v : tri) {
      within = within && distance[std::size_t(v)] <= radius;
      at_centre = at_centre || v == centre;
    }
    inside[std::size_t(t)] = within;
    if (within && at_centre) seeds.push_back(t);
  }
  const std::vector<std::vector<int>> neighbours = neighbours_within(mesh, inside);
  std::vector<char> kept(mesh.triangles.size(), 0);
  std::vector<int> stack = seeds;
  for (int t : seeds) kept[std::size_t(t)] = 1;
  while (!stack.empty()) {
    const int t = stack.back();
    stack.pop_back();
    for (int u : neighbours[std::size_t(t)])
      if (!kept[std::size_t(u)]) kept[std::size_t(u)] = 1, stack.push_back(u);
  }
  TriangleMesh part;
  std::vector<int> renumbered(mesh.positions.size(), -1);
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    if (!kept[std::size_t(t)]) continue;
    Triangle out{};
    for (int c = 0; c < 3; ++c) {
      int& v = renumbered[std::size_t(mesh.triangles[std::size_t(t)][std::size_t(c)])];
      if (v < 0) {
        v = int(part.positions.size());
        part.positions.push_back(
            mesh.positions[std::size_t(mesh.triangles[std::size_t(t)][std::size_t(c)])]);
      }
      out[std::size_t(c)] = v;
    }
    part.triangles.push_back(out);
  }
  return part;
}

}  // namespace reebdex
