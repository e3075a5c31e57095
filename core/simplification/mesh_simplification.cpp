#include "core/simplification/mesh_simplification.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <new>
#include <utility>
#include <vector>

#include "core/base/parallel_for.h"

namespace reebdex {
namespace {

// Positions as meshoptimizer takes them: float, the bounding box's centre at 0 and its largest
// side 1, so that no coordinate over- or underflows a float (the file may be in any units).
std::vector<float> unit_float_positions(const std::vector<Vec3>& positions) {
  Vec3 low = positions.empty() ? Vec3{} : positions[0], high = low;
  for (const Vec3& p : positions) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
  }
  const Vec3 centre = lerp(low, high, 0.5);
  const double side = std::max({high.x - low.x, high.y - low.y, high.z - low.z});
  const double scale = side > 0 && std::isfinite(side) ? 1 / side : 1;
  std::vector<float> out(3 * positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v) {
    out[3 * v] = static_cast<float>((positions[v].x - centre.x) * scale);
    out[3 * v + 1] = static_cast<float>((positions[v].y - centre.y) * scale);
    out[3 * v + 2] = static_cast<float>((positions[v].z - centre.z) * scale);
  }
  return out;
}

std::array<unsigned, 3> sorted_corners(const unsigned* t) {
  std::array<unsigned, 3> k = {t[0], t[1], t[2]};
  std::sort(k.begin(), k.end());
  return k;
}

// Collapses that pinch a thin spot (a vertex of valence 3, two sheets close together) can leave
// two faces back to back on the same three vertices, or an edge with three or four faces, which
// no manifold has. Those faces go (every copy of a repeated face, every face of such an edge);
// the small holes left are capped by cleaning. Returns how many faces went.
int remove_folds(std::vector<unsigned>& indices) {
  const std::size_t faces = indices.size() / 3;
  std::vector<char> drop(faces, 0);
  // Repeated vertex sets, whatever the orientation, and faces with a repeated corner.
  std::vector<std::uint32_t> order(faces);
  for (std::size_t f = 0; f < faces; ++f) order[f] = static_cast<std::uint32_t>(f);
  auto key = [&](std::uint32_t f) { return sorted_corners(&indices[3 * f]); };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const auto ka = key(a), kb = key(b);
    return ka != kb ? ka < kb : a < b;
  });
  for (std::size_t i = 0; i < faces;) {
    std::size_t j = i + 1;
    while (j < faces && key(order[j]) == key(order[i])) ++j;
    const auto k = key(order[i]);
    const bool degenerate = k[0] == k[1] || k[1] == k[2];
    if (j - i > 1 || degenerate)
      for (std::size_t m = i; m < j; ++m) drop[order[m]] = 1;
    i = j;
  }
  // Edges with more than two of the remaining faces: (lower, higher, face) sorted.
  std::vector<std::array<std::uint32_t, 3>> edges;
  edges.reserve(indices.size());
  for (std::size_t f = 0; f < faces; ++f) {
    if (drop[f]) continue;
    for (int c = 0; c < 3; ++c) {
      const unsigned a = indices[3 * f + c], b = indices[3 * f + (c + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(f)});
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j][0] == edges[i][0] && edges[j][1] == edges[i][1]) ++j;
    if (j - i > 2)
      for (std::size_t m = i; m < j; ++m) drop[edges[m][2]] = 1;
    i = j;
  }
  std::size_t kept = 0;
  for (std::size_t f = 0; f < faces; ++f) {
    if (drop[f]) continue;
    for (int c = 0; c < 3; ++c) indices[3 * kept + c] = indices[3 * f + c];
    ++kept;
  }
  indices.resize(3 * kept);
  return static_cast<int>(faces - kept);
}

// Quadric edge collapses of `indices` (global vertex ids) down to about target_indices; no error
// bound: the budget decides, as its setting says (1e9 of the extent is never reached). The
// vertices the faces use are numbered compactly first, so that meshoptimizer's per-vertex arrays
// are of the part's size.
std::vector<unsigned> collapse_edges(const std::vector<float>& positions,
                                     const std::vector<unsigned>& indices,
                                     std::size_t target_indices, unsigned options, float& error) {
  std::vector<unsigned> local(positions.size() / 3, ~0u), global;
  std::vector<float> part_positions;
  std::vector<unsigned> part(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i) {
    unsigned& id = local[indices[i]];
    if (id == ~0u) {
      id = static_cast<unsigned>(global.size());
      global.push_back(indices[i]);
      part_positions.insert(part_positions.end(), &positions[3 * indices[i]],
                            &positions[3 * indices[i]] + 3);
    }
    part[i] = id;
  }
  local = {};
  std::vector<unsigned> simplified(part.size());
  simplified.resize(meshopt_simplify(simplified.data(), part.data(), part.size(),
                                     part_positions.data(), global.size(), 3 * sizeof(float),
                                     target_indices, 1e9f, options, &error));
  for (unsigned& v : simplified) v = global[v];
  return simplified;
}

// The faces on either side of the median of their centroids along the box's longest axis (ties
// by face index: deterministic). Each half is simplified with its cut locked, so that the halves
// still meet along it, on two threads: meshoptimizer's collapses are most of a large mesh's
// analysis (README, "Benchmark").
std::array<std::vector<unsigned>, 2> split_in_halves(const std::vector<float>& positions,
                                                     const std::vector<unsigned>& indices) {
  const std::size_t faces = indices.size() / 3;
  std::array<float, 3> low = {positions[0], positions[1], positions[2]}, high = low;
  for (std::size_t v = 0; v < positions.size(); v += 3)
    for (int a = 0; a < 3; ++a) {
      low[a] = std::min(low[a], positions[v + a]);
      high[a] = std::max(high[a], positions[v + a]);
    }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (high[a] - low[a] > high[axis] - low[axis]) axis = a;
  std::vector<std::pair<float, std::uint32_t>> keys(faces);
  for (std::size_t f = 0; f < faces; ++f)
    keys[f] = {positions[3 * indices[3 * f] + axis] + positions[3 * indices[3 * f + 1] + axis] +
                   positions[3 * indices[3 * f + 2] + axis],
               static_cast<std::uint32_t>(f)};
  std::nth_element(keys.begin(), keys.begin() + faces / 2, keys.end());
  std::vector<char> first(faces, 0);
  for (std::size_t i = 0; i < faces / 2; ++i) first[keys[i].second] = 1;
  std::array<std::vector<unsigned>, 2> halves;
  for (int h = 0; h < 2; ++h) halves[h].reserve(3 * (faces / 2 + 1));
  for (std::size_t f = 0; f < faces; ++f)
    halves[first[f] ? 0 : 1].insert(halves[first[f] ? 0 : 1].end(), &indices[3 * f],
                                    &indices[3 * f] + 3);
  return halves;
}

}  // namespace

SimplifiedMesh simplify_mesh(const TriangleMesh& mesh, int target_vertices,
                             const SimplifyOptions& options) {
  SimplifiedMesh out;
  if (mesh.vertex_count() <= target_vertices) {
    out.mesh = mesh;
    return out;
  }
  std::vector<unsigned> indices(3 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) indices[3 * t + c] = static_cast<unsigned>(mesh.triangles[t][c]);
  {
    const std::vector<float> positions = unit_float_positions(mesh.positions);
    // A closed surface has about twice as many faces as vertices; slightly fewer (2V - 4 for a
    // sphere), so a target just below the vertex count must not ask meshoptimizer for more
    // indices than there are: its assertion would abort the process.
    const std::size_t target_indices =
        std::min(6 * static_cast<std::size_t>(target_vertices), indices.size());
    if (indices.size() / 3 <= options.halved_above_faces) {
      float error = 0;
      indices = collapse_edges(positions, indices, target_indices, 0, error);
      out.relative_error = error;
    } else {
      std::array<std::vector<unsigned>, 2> halves = split_in_halves(positions, indices);
      indices = {};
      std::array<float, 2> errors{};
      // Each half's share of the target, by its faces (fixed before either half changes).
      const std::size_t all = halves[0].size() + halves[1].size();
      const std::array<std::size_t, 2> shares = {target_indices * halves[0].size() / all,
                                                 target_indices * halves[1].size() / all};
      std::atomic<bool> out_of_memory = false;
      parallel_for(2, options.threads, [&](std::size_t h) {
        try {
          halves[h] = collapse_edges(positions, halves[h], shares[h], meshopt_SimplifyLockBorder,
                                     errors[h]);
        } catch (const std::bad_alloc&) {
          out_of_memory = true;  // a thread must not throw; rethrown on the caller's
        }
      });
      if (out_of_memory) throw std::bad_alloc();
      indices = std::move(halves[0]);
      indices.insert(indices.end(), halves[1].begin(), halves[1].end());
      out.relative_error = std::max(errors[0], errors[1]);
    }
  }
  out.removed_fold_faces = remove_folds(indices);
  // The vertices still used, in input order.
  std::vector<int> new_index(mesh.positions.size(), -1);
  for (unsigned v : indices) new_index[v] = 0;
  for (std::size_t v = 0; v < new_index.size(); ++v) {
    if (new_index[v] < 0) continue;
    new_index[v] = out.mesh.vertex_count();
    out.mesh.positions.push_back(mesh.positions[v]);
  }
  out.mesh.triangles.reserve(indices.size() / 3);
  for (std::size_t i = 0; i < indices.size(); i += 3)
    out.mesh.triangles.push_back(
        {new_index[indices[i]], new_index[indices[i + 1]], new_index[indices[i + 2]]});
  return out;
}

std::string simplification_message(int from_vertices, const SimplifiedMesh& simplified) {
  char error[32];
  std::snprintf(error, sizeof error, "%.2g", simplified.relative_error);
  std::string message = "from " + std::to_string(from_vertices) + " to " +
                        std::to_string(simplified.mesh.vertex_count()) +
                        " vertices (quadric edge collapses, largest error " + error +
                        " of the mesh's extent";
  if (simplified.removed_fold_faces > 0)
    message += "; " + std::to_string(simplified.removed_fold_faces) +
               " faces of folds removed, their holes capped";
  return message + ")";
}

}  // namespace reebdex
