// Closing small holes: every boundary loop is capped by a fan of triangles around a new vertex at
// the loop's centroid, oriented like its neighbours. A loop too large for a cap to be a plausible
// repair (its disk-area estimate perimeter^2 / (4 pi) above a fraction of the surface area) means
// the mesh is open, not damaged, and is refused.
#include <numbers>
#include <string>
#include <vector>

#include "core/cleaning/cleaning_steps.h"

namespace reebdex {
namespace {

struct BoundaryLoop {
  std::vector<int> vertices;  // in the loop's direction: opposite to the faces along it
  double perimeter = 0;
};

double cap_area_estimate(double perimeter) {
  return perimeter * perimeter / (4 * std::numbers::pi);
}

// The loops in the order of their first boundary edge. After vertex splitting every vertex has at
// most one outgoing boundary edge, so the loops are simple and disjoint.
Result<std::vector<BoundaryLoop>> boundary_loops(const CleaningState& state,
                                                 const EdgeTable& edges) {
  const std::vector<Triangle>& triangles = state.triangles;
  std::vector<int> next(state.positions.size(), -1);
  std::vector<int> starts;
  for (int h : edges.boundary_half_edges()) {
    int from = half_edge_to(triangles, h), to = half_edge_from(triangles, h);
    if (next[from] >= 0)
      return make_error("mesh_not_manifold",
                        "vertex " + std::to_string(from) + " lies on two boundary loops");
    next[from] = to;
    starts.push_back(from);
  }
  std::vector<char> visited(state.positions.size(), 0);
  std::vector<BoundaryLoop> loops;
  for (int start : starts) {
    if (visited[start]) continue;
    BoundaryLoop loop;
    for (int v = start; !visited[v]; v = next[v]) {
      if (next[v] < 0)
        return make_error("mesh_not_manifold", "the boundary at vertex " + std::to_string(v) +
                                                   " does not close into a loop");
      visited[v] = 1;
      loop.vertices.push_back(v);
      loop.perimeter += norm(state.positions[next[v]] - state.positions[v]);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

void cap(const BoundaryLoop& loop, CleaningState& state) {
  Vec3 centroid;
  for (int v : loop.vertices) centroid = centroid + state.positions[v];
  centroid = centroid * (1.0 / static_cast<double>(loop.vertices.size()));
  const int c = static_cast<int>(state.positions.size());
  state.positions.push_back(centroid);
  const std::size_t n = loop.vertices.size();
  for (std::size_t i = 0; i < n; ++i)
    state.triangles.push_back({loop.vertices[i], loop.vertices[(i + 1) % n], c});
  state.caps.push_back({c, loop.perimeter / (2 * std::numbers::pi)});
}

}  // namespace

std::optional<Error> fill_holes(CleaningState& state, const EdgeTable& edges,
                                double max_hole_area_fraction) {
  Result<std::vector<BoundaryLoop>> loops = boundary_loops(state, edges);
  if (!loops) return loops.error();
  if (loops->empty()) return std::nullopt;
  double area = 0;
  for (const Triangle& t : state.triangles)
    area += triangle_area(state.positions[t[0]], state.positions[t[1]], state.positions[t[2]]);
  const BoundaryLoop* largest = &loops->front();
  int boundary_edges = 0;
  for (const BoundaryLoop& loop : *loops) {
    if (loop.perimeter > largest->perimeter) largest = &loop;
    boundary_edges += static_cast<int>(loop.vertices.size());
  }
  const double estimate = cap_area_estimate(largest->perimeter);
  if (!(estimate <= max_hole_area_fraction * area))
    return make_error("mesh_open",
                      "the mesh is open: a boundary loop of " +
                          std::to_string(largest->vertices.size()) + " edges and perimeter " +
                          format_number(state.file_length(largest->perimeter)) +
                          " would need a cap of about " + format_number(state.file_area(estimate)) +
                          ", more than " + format_number(100 * max_hole_area_fraction) +
                          "% of the surface area " + format_number(state.file_area(area)) + " (" +
                          std::to_string(loops->size()) + " boundary loops)");
  for (const BoundaryLoop& loop : *loops) cap(loop, state);
  state.record("filled_holes", static_cast<int>(loops->size()),
               "filled " + std::to_string(loops->size()) + " holes with " +
                   std::to_string(boundary_edges) + " boundary edges in all (largest perimeter " +
                   format_number(state.file_length(largest->perimeter)) + ")");
  return std::nullopt;
}

}  // namespace reebdex
