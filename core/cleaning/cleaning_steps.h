// Internal to clean_mesh: the working state and the repair steps, run in this order by
// mesh_cleaning.cpp. Each step records a Repair when it changed something, or fails with an Error.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/base/analysis_deadline.h"
#include "core/base/result.h"
#include "core/cleaning/mesh_cleaning.h"
#include "core/mesh/edge_table.h"
#include "core/mesh/hole_cap.h"
#include "core/mesh/mesh.h"

namespace reebdex {

struct CleaningState {
  std::vector<Vec3> positions;  // input numbering (messages name input vertex ids); repairs append
  std::vector<Triangle> triangles;
  // The input vertex of every corner, before merging: vertex splitting gives a fan that merging
  // only pinched to another one its own vertex back. Kept in step with triangles until then;
  // empty if merging changed nothing.
  std::vector<Triangle> sources;
  std::vector<Repair> repairs;
  std::vector<HoleCap> caps;  // the holes filled, in state numbering and units
  // Positions are multiplied by 2^scale_exponent once outliers are gone (power_of_two_scale.h);
  // lengths and areas in messages are given back in the file's units.
  int scale_exponent = 0;
  // The share of the area in the components that were dropped (0 if none was).
  double dropped_area_fraction = 0;

  double file_length(double length) const { return std::ldexp(length, -scale_exponent); }
  double file_area(double area) const { return std::ldexp(area, -2 * scale_exponent); }

  void record(const char* kind, int count, std::string message) {
    if (count > 0) repairs.push_back(Repair{kind, count, std::move(message)});
  }

  // Keeps the triangles (and their sources) for which keep(t) holds, in order.
  template <class Keep>
  void keep_triangles(Keep keep) {
    std::size_t kept = 0;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      if (!keep(t)) continue;
      triangles[kept] = triangles[t];
      if (!sources.empty()) sources[kept] = sources[t];
      ++kept;
    }
    triangles.resize(kept);
    if (!sources.empty()) sources.resize(kept);
  }
};

// Numbers in repair and error messages: four significant digits.
inline std::string format_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", x);
  return text;
}

// soup_repairs.cpp: from polygons to distinct, non-degenerate triangles over merged vertices.
// Stops between the two halves (each about half a second on 2M vertices) once the deadline is
// reached, leaving the state incomplete: the caller checks the deadline.
void merge_and_triangulate(const PolygonSoup& soup, CleaningState& state,
                           const AnalysisDeadline& deadline);
void drop_degenerate_faces(CleaningState& state);
// Stops, changing nothing, once the deadline is reached.
void drop_duplicate_faces(CleaningState& state, const AnalysisDeadline& deadline);

// outlier_vertices.cpp: drops vertices far outside the rest of the mesh with their faces (in the
// file's units, before scaling; run before anything is judged against the mesh's size).
void remove_outlier_vertices(CleaningState& state);

// manifold_repairs.cpp
std::optional<Error> check_manifold_edges(const CleaningState& state, const EdgeTable& edges);
// Keeps the largest edge-connected component, consistently oriented; `changed` tells whether any
// face was dropped or flipped (which invalidates the edge table).
std::optional<Error> keep_largest_component_oriented(CleaningState& state, const EdgeTable& edges,
                                                     bool& changed);
// vertex_splitting.cpp. Also decides, and records, which merges of duplicate vertices stay.
void split_nonmanifold_vertices(CleaningState& state, const EdgeTable& edges);

// hole_filling.cpp; the edge table may predate vertex splitting.
std::optional<Error> fill_holes(CleaningState& state, const EdgeTable& edges,
                                double max_hole_area_fraction);

}  // namespace reebdex
