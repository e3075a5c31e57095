#include "core/simplification/mesh_simplification.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <new>
#include <span>
#include <thread>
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
  // Repeated vertex sets, whatever the orientation, and faces with a repeated corner. Sorted with
  // their keys beside them: computed in the comparison, they were most of the removal's time.
  std::vector<std::pair<std::array<unsigned, 3>, std::uint32_t>> keyed(faces);
  for (std::size_t f = 0; f < faces; ++f)
    keyed[f] = {sorted_corners(&indices[3 * f]), static_cast<std::uint32_t>(f)};
  std::sort(keyed.begin(), keyed.end());
  for (std::size_t i = 0; i < faces;) {
    std::size_t j = i + 1;
    while (j < faces && keyed[j].first == keyed[i].first) ++j;
    const auto& k = keyed[i].first;
    const bool degenerate = k[0] == k[1] || k[1] == k[2];
    if (j - i > 1 || degenerate)
      for (std::size_t m = i; m < j; ++m) drop[keyed[m].second] = 1;
    i = j;
  }
  keyed = {};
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
// bound: the budget decides, as its setting says (1e9 of the extent is never reached). The error
// comes back in the units of `positions` (the mesh's extent is 1). The vertices the faces use are
// numbered compactly first, in the order the faces use them, so that meshoptimizer's per-vertex
// arrays are of the part's size and its accesses stay local. `local` (one entry per vertex, all
// ~0u) is scratch, left as it was found.
std::vector<unsigned> collapse_edges(const std::vector<float>& positions,
                                     std::span<const unsigned> indices, std::size_t target_indices,
                                     unsigned options, std::vector<unsigned>& local, float& error) {
  if (indices.empty()) return {};
  std::vector<unsigned> global;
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
  for (unsigned v : global) local[v] = ~0u;
  // meshoptimizer's error is relative to the extent of what it is given: a part's, here the mesh's.
  std::array<float, 3> low = {part_positions[0], part_positions[1], part_positions[2]}, high = low;
  for (std::size_t v = 0; v < part_positions.size(); v += 3)
    for (int a = 0; a < 3; ++a) {
      low[a] = std::min(low[a], part_positions[v + a]);
      high[a] = std::max(high[a], part_positions[v + a]);
    }
  const float extent = std::max({high[0] - low[0], high[1] - low[1], high[2] - low[2]});
  std::vector<unsigned> simplified(part.size());
  simplified.resize(meshopt_simplify(simplified.data(), part.data(), part.size(),
                                     part_positions.data(), global.size(), 3 * sizeof(float),
                                     std::min(target_indices, part.size()), 1e9f, options, &error));
  for (unsigned& v : simplified) v = global[v];
  error *= extent;
  return simplified;
}

std::vector<unsigned> collapse_edges(const std::vector<float>& positions,
                                     std::span<const unsigned> indices, std::size_t target_indices,
                                     float& error) {
  std::vector<unsigned> local(positions.size() / 3, ~0u);
  return collapse_edges(positions, indices, target_indices, 0, local, error);
}

// A large mesh in parts: its faces in the order of their centroids along a Morton curve
// (meshoptimizer's spatial sort), cut into runs of about part_faces, each run collapsed with its
// border locked to its share of `headroom` times the target, on the threads, then the whole once
// more, unlocked, to the target, which thins the parts' borders like the rest. Why: on 4M faces
// meshoptimizer's collapses are most of an analysis, and parts of a few ten thousand faces keep
// its arrays in the caches (docs/choices.md, "Simplification": under half the CPU time of two
// halves, the same largest error).
// The result depends on the parts, never on the thread count.
std::vector<unsigned> collapse_in_parts(const std::vector<float>& positions,
                                        std::vector<unsigned> indices, std::size_t target_indices,
                                        const SimplifyOptions& options, float& error) {
  {
    std::vector<unsigned> sorted(indices.size());
    meshopt_spatialSortTriangles(sorted.data(), indices.data(), indices.size(), positions.data(),
                                 positions.size() / 3, 3 * sizeof(float));
    indices.swap(sorted);
  }
  if (options.deadline && options.deadline->passed()) return {};
  const std::size_t faces = indices.size() / 3;
  const std::size_t part_faces = std::max<std::size_t>(options.part_faces, 1);
  const std::size_t parts = (faces + part_faces - 1) / part_faces;
  const double share = options.part_headroom * static_cast<double>(target_indices) /
                       static_cast<double>(indices.size());
  std::vector<std::vector<unsigned>> collapsed(parts);
  std::vector<float> errors(parts, 0);
  std::atomic<std::size_t> next = 0;
  std::atomic<bool> out_of_memory = false, stop = false;
  const std::thread::id caller = std::this_thread::get_id();
  parallel_for(
      std::min(parts, static_cast<std::size_t>(worker_count(options.threads))), options.threads,
      [&](std::size_t) {
        try {
          std::vector<unsigned> local(positions.size() / 3, ~0u);
          for (std::size_t p; !stop && (p = next.fetch_add(1)) < parts;) {
            const std::size_t first = 3 * (faces * p / parts);
            const std::size_t last = 3 * (faces * (p + 1) / parts);
            const auto run = std::span<const unsigned>(indices).subspan(first, last - first);
            const std::size_t target = 3 * static_cast<std::size_t>(share * (last - first) / 3);
            collapsed[p] = collapse_edges(positions, run, target, meshopt_SimplifyLockBorder, local,
                                          errors[p]);
            if (options.deadline && std::this_thread::get_id() == caller &&
                options.deadline->passed())
              stop = true;
          }
        } catch (const std::bad_alloc&) {
          out_of_memory = true;  // a thread must not throw; rethrown on the caller's
        }
      });
  if (out_of_memory) throw std::bad_alloc();
  if (stop) return {};
  indices.clear();
  for (std::vector<unsigned>& part : collapsed) {
    indices.insert(indices.end(), part.begin(), part.end());
    part = {};
  }
  const float parts_error = *std::max_element(errors.begin(), errors.end());
  indices = collapse_edges(positions, indices, target_indices, error);
  // The final pass measures from the parts' result: the two errors add up at most.
  error += parts_error;
  return indices;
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
    float error = 0;
    const bool in_parts =
        indices.size() / 3 > options.parts_above_faces &&
        options.part_headroom * static_cast<double>(target_indices) < indices.size();
    if (!in_parts)
      indices = collapse_edges(positions, indices, target_indices, error);
    else
      indices = collapse_in_parts(positions, std::move(indices), target_indices, options, error);
    out.relative_error = error;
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
