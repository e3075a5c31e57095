#include "core/mesh_connectivity.h"

#include <string>

namespace reebdex {
namespace {

// Orders the link edges (a -> b) of one vertex into a single cycle. Returns false when they do
// not form exactly one cycle.
bool chain_link(std::span<const int> from, std::span<const int> to, std::span<const int> tris,
                std::span<int> ring_out, std::span<int> tris_out) {
  const std::size_t n = from.size();
  std::size_t current = 0;
  for (std::size_t k = 0; k < n; ++k) {
    ring_out[k] = from[current];
    tris_out[k] = tris[current];
    const int next_vertex = to[current];
    std::size_t next = n;
    for (std::size_t j = 0; j < n; ++j)
      if (from[j] == next_vertex) {
        if (next != n) return false;  // two link edges leave the same vertex: not a disk link
        next = j;
      }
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
  for (int v = 0; v < nv; ++v) {
    const int begin = c.offsets_[v], n = c.offsets_[v + 1] - begin;
    if (n < 3 ||
        !chain_link({from.data() + begin, std::size_t(n)}, {to.data() + begin, std::size_t(n)},
                    {tris.data() + begin, std::size_t(n)}, {c.ring_.data() + begin, std::size_t(n)},
                    {c.ring_triangles_.data() + begin, std::size_t(n)}))
      return make_error("mesh_not_manifold",
                        "vertex " + std::to_string(v) + " is not surrounded by one closed fan");
  }

  // The triangle across edge (u -> w) of t is the one around w whose link edge starts at u...
  // found by scanning w's fan, which is short.
  c.neighbours_.assign(3 * nt, -1);
  for (int t = 0; t < nt; ++t)
    for (int i = 0; i < 3; ++i) {
      const int u = mesh.triangles[t][i], w = mesh.triangles[t][(i + 1) % 3];
      for (int tri : c.triangles_around(u)) {
        if (tri == t) continue;
        const Triangle& o = mesh.triangles[tri];
        for (int j = 0; j < 3; ++j)
          if (o[j] == w && o[(j + 1) % 3] == u) c.neighbours_[3 * t + i] = tri;
      }
      if (c.neighbours_[3 * t + i] < 0)
        return make_error("mesh_not_manifold", "edge " + std::to_string(u) + "-" +
                                                   std::to_string(w) + " has no opposite triangle");
    }
  return c;
}

}  // namespace reebdex
