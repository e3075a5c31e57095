// clean_mesh: the repair steps in order (see cleaning_steps.h), then the checks that the result
// is a closed oriented manifold, its Euler characteristic and genus, and a compact numbering.
#include "core/cleaning/mesh_cleaning.h"

#include <algorithm>
#include <climits>
#include <iterator>
#include <new>
#include <string>
#include <string_view>

#include "core/cleaning/cleaning_steps.h"
#include "core/cleaning/power_of_two_scale.h"
#include "core/mesh/edge_table.h"
#include "core/reading/soup_validation.h"

namespace reebdex {
namespace {

int vertex_count(const CleaningState& state) {
  return static_cast<int>(state.positions.size());
}

double total_area(const CleaningState& state) {
  double area = 0;
  for (const Triangle& t : state.triangles)
    area += triangle_area(state.positions[t[0]], state.positions[t[1]], state.positions[t[2]]);
  return area;
}

// Every edge has exactly two faces running along it in opposite directions. The repairs
// guarantee it; checked so that a defect they missed cannot pass silently.
std::optional<Error> check_closed(const CleaningState& state, const EdgeTable& edges) {
  const std::vector<Triangle>& triangles = state.triangles;
  for (int h = 0; h < 3 * static_cast<int>(triangles.size()); ++h) {
    int o = edges.opposite(h);
    if (o < 0 || half_edge_from(triangles, o) != half_edge_to(triangles, h))
      return make_error("mesh_not_manifold",
                        "after repairs, the edge from vertex " +
                            std::to_string(half_edge_from(triangles, h)) + " to " +
                            std::to_string(half_edge_to(triangles, h)) +
                            " does not have exactly two faces of opposite orientation");
  }
  return std::nullopt;
}

// Drops unreferenced vertices, keeping the relative order of the others; `new_index` maps the
// state's vertex ids to the mesh's.
TriangleMesh compact(const CleaningState& state, std::vector<int>& new_index) {
  new_index.assign(state.positions.size(), -1);
  for (const Triangle& t : state.triangles)
    for (int v : t) new_index[v] = 0;
  TriangleMesh mesh;
  for (int v = 0; v < vertex_count(state); ++v) {
    if (new_index[v] < 0) continue;
    new_index[v] = mesh.vertex_count();
    mesh.positions.push_back(state.positions[v]);
  }
  mesh.triangles.reserve(state.triangles.size());
  for (const Triangle& t : state.triangles)
    mesh.triangles.push_back({new_index[t[0]], new_index[t[1]], new_index[t[2]]});
  return mesh;
}

std::optional<Error> no_area_error(const CleaningState& state, std::size_t input_faces) {
  if (state.triangles.empty())
    return make_error("mesh_no_area",
                      "none of the " + std::to_string(input_faces) +
                          " faces has an area (fewer than 3 distinct vertices, or flat within "
                          "rounding: an area below 1e-14 of its longest edge squared)");
  if (!(total_area(state) > 0)) return make_error("mesh_no_area", "the surface area is zero");
  return std::nullopt;
}

// Repairs in pipeline order, whichever step found out about them (merges are settled when
// vertices are split).
void sort_repairs(std::vector<Repair>& repairs) {
  static constexpr std::string_view kOrder[] = {"dropped_unreferenced_vertices",
                                                "merged_duplicate_vertices",
                                                "triangulated_polygons",
                                                "removed_outlier_vertices",
                                                "dropped_degenerate_faces",
                                                "dropped_duplicate_faces",
                                                "dropped_components",
                                                "reoriented_faces",
                                                "split_nonmanifold_vertices",
                                                "filled_holes"};
  auto rank = [](const Repair& r) {
    return std::find(std::begin(kOrder), std::end(kOrder), r.kind) - std::begin(kOrder);
  };
  std::stable_sort(repairs.begin(), repairs.end(),
                   [&](const Repair& a, const Repair& b) { return rank(a) < rank(b); });
}

Result<CleanMesh> run_steps(const PolygonSoup& soup, const CleanOptions& options,
                            const AnalysisDeadline& deadline) {
  CleaningState state;
  merge_and_triangulate(soup, state, deadline);
  if (auto stop = deadline.reached()) return *stop;
  remove_outlier_vertices(state);
  // From here on the largest side of the box is in [0.5, 1): exact, and nothing overflows.
  state.scale_exponent = normalising_exponent(state.positions, state.triangles);
  scale_positions(state.positions, state.scale_exponent);
  drop_degenerate_faces(state);
  if (auto stop = deadline.reached()) return *stop;
  drop_duplicate_faces(state, deadline);
  if (auto error = no_area_error(state, soup.faces.size())) return *error;
  if (auto stop = deadline.reached()) return *stop;
  // One edge table, rebuilt only when a step changed the triangles' indices or corner order.
  EdgeTable edges(state.triangles, vertex_count(state));
  if (auto error = check_manifold_edges(state, edges)) return *error;
  if (auto stop = deadline.reached()) return *stop;
  bool changed = false;
  if (auto error = keep_largest_component_oriented(state, edges, changed)) return *error;
  if (changed) edges.rebuild(state.triangles, vertex_count(state));
  if (auto stop = deadline.reached()) return *stop;
  split_nonmanifold_vertices(state, edges);
  if (auto stop = deadline.reached()) return *stop;
  const std::size_t before_filling = state.triangles.size();
  if (auto error = fill_holes(state, edges, options.max_hole_area_fraction)) return *error;
  if (state.triangles.size() != before_filling) edges.rebuild(state.triangles, vertex_count(state));
  if (auto error = no_area_error(state, soup.faces.size())) return *error;
  if (auto error = check_closed(state, edges)) return *error;
  if (auto stop = deadline.reached()) return *stop;

  CleanMesh result;
  std::vector<int> new_index;
  result.mesh = compact(state, new_index);
  for (const HoleCap& c : state.caps)
    result.caps.push_back({new_index[c.centre], state.file_length(c.radius)});
  scale_positions(result.mesh.positions, -state.scale_exponent);
  sort_repairs(state.repairs);
  result.repairs = soup.reading_repairs;
  result.repairs.insert(result.repairs.end(), state.repairs.begin(), state.repairs.end());
  result.euler_characteristic =
      result.mesh.vertex_count() - edges.edge_count() + result.mesh.triangle_count();
  result.genus = (2 - result.euler_characteristic) / 2;
  result.dropped_area_fraction = state.dropped_area_fraction;
  return result;
}

}  // namespace

Result<CleanMesh> clean_mesh(const PolygonSoup& soup, const CleanOptions& options,
                             const AnalysisDeadline& deadline) {
  if (auto error = validate_soup(soup, options.max_vertices)) return *error;
  // A point cloud (a scan's PLY, an OBJ of "v" lines only): the file's fault, named as such.
  if (soup.faces.empty())
    return make_error("mesh_no_faces", "the file has " + std::to_string(soup.positions.size()) +
                                           " vertices but no faces (points or lines only)");
  if (auto stop = deadline.reached()) return *stop;
  // Triangle corners are numbered with int; polygons become size - 2 triangles.
  std::size_t triangles = 0;
  for (const auto& face : soup.faces) triangles += face.size() > 2 ? face.size() - 2 : 0;
  if (soup.positions.size() > static_cast<std::size_t>(INT_MAX / 4) ||
      triangles > static_cast<std::size_t>(INT_MAX / 4))
    return make_error("mesh_too_many_faces", "the mesh is too large to index: " +
                                                 std::to_string(triangles) + " triangles");
  try {
    return run_steps(soup, options, deadline);
  } catch (const std::bad_alloc&) {
    return make_error("out_of_memory", "not enough memory to clean the mesh");
  }
}

}  // namespace reebdex
