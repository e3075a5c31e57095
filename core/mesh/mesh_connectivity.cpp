#include "core/mesh/mesh_connectivity.h"

#include <algorithm>
#include <string>

namespace reebdex {
namespace {

// Orders the link edges (a -> b) of one vertex into a single cycle. Returns false when they do
// not form exactly one cycle. Edges are looked up by their start through a sorted index, so a
// vertex of valence d costs d log d (fan caps of hole filling have valences in the hundreds).
bool chain_link(std::span<const int> from, std::span<const int> to, std::span<const int> tris,
                std::span<int> ring_out, std::span<int> tris_out, std::vector<int>& by_start) {
  const std::size_t n = from.size();
  by_start.resize(n);
  for (std::size_t j = 0; j < n; ++j) by_start[j] = int(j);
  std::sort(by_start.begin(), by_start.end(), [&](int a, int b) { return from[a] < from[b]; });
  for (std::size_t j = 1; j < n; ++j)
    if (from[by_start[j]] == from[by_start[j - 1]]) return false;  // not a disk link
  auto starting_at = [&](int vertex) -> std::size_t {
    auto it = std::lower_bound(by_start.begin(), by_start.end(), vertex,
                               [&](int edge, int v) { return from[edge] < v; });
    return it != by_start.end() && from[*it] == vertex ? std::size_t(*it) : n;
  };
  std::size_t current = 0;
  for (std::size_t k = 0; k < n; ++k) {
    ring_out[k] = from[current];
    tris_out[k] = tris[current];
    const std::size_t next = starting_at(to[current]);
    if (next == n) return false;
    if (k + 1 < n && next == 0) return false;  // closed a shorter cycle: several fans
    current = next;
  }
  return current == 0;
}

}  // namespace

Result<MeshConnectivity> MeshConnectivity::build(const TriangleMesh& mesh) {
  const int nv = mesh.vertex_count();
  const int nt = mesh.triangle_count();
  MeshConnectivity c;
  c.offsets_.assign(nv + 1, 0);
  for (const Triangle& t : mesh.triangles)
    for (int v : t) ++c.offsets_[v + 1];
  for (int v = 0; v < nv; ++v) c.offsets_[v + 1] += c.offsets_[v];

  // Link edges per vertex: in triangle (v, a, b) the link of v has the edge a -> b.
  const std::size_t total = c.offsets_[nv];
  std::vector<int> from(total), to(total), tris(total);
  std::vector<int> fill(c.offsets_.begin(), c.offsets_.end() - 1);
  for (int t = 0; t < nt; ++t)
    for (int i = 0; i < 3; ++i) {
      const int v = mesh.triangles[t][i];
      const int slot = fill[v]++;
      from[slot] = mesh.triangles[t][(i + 1) % 3];
      to[slot] = mesh.triangles[t][(i + 2) % 3];
      tris[slot] = t;
    }

  c.ring_.resize(total);
  c.ring_triangles_.resize(total);
  std::vector<int> by_start;
  for (int v = 0; v < nv; ++v) {
    const int begin = c.offsets_[v], n = c.offsets_[v + 1] - begin;
    if (n < 3 ||
        !chain_link({from.data() + begin, std::size_t(n)}, {to.data() + begin, std::size_t(n)},
                    {tris.data() + begin, std::size_t(n)}, {c.ring_.data() + begin, std::size_t(n)},
                    {c.ring_triangles_.data() + begin, std::size_t(n)}, by_start))
      return make_error("mesh_not_manifold",
                        "vertex " + std::to_string(v) + " is not surrounded by one closed fan");
  }

  // In u's fan, triangles_around(u)[i] spans (ring[i], ring[i+1]) and the one before it spans
  // (ring[i-1], ring[i]): so across the edge from u to ring[i] lies the previous fan triangle.
  c.neighbours_.assign(3 * nt, -1);
  for (int u = 0; u < nv; ++u) {
    const auto fan = c.triangles_around(u);
    const int n = int(fan.size());
    for (int i = 0; i < n; ++i) {
      const int t = fan[i], w = c.ring_[c.offsets_[u] + i];
      const Triangle& tri = mesh.triangles[t];
      const int corner = tri[0] == u ? 0 : tri[1] == u ? 1 : 2;
      if (tri[(corner + 1) % 3] != w)
        return make_error("mesh_not_manifold",
                          "vertex " + std::to_string(u) + " has an inconsistent fan");
      c.neighbours_[3 * t + corner] = fan[(i + n - 1) % n];
    }
  }
  return c;
}

}  // namespace reebdex
