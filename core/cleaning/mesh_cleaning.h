// From a PolygonSoup as read to a closed, consistently oriented triangle 2-manifold with known
// genus, repairing what can safely be repaired and saying so, refusing the rest with an error that
// names the defect.
//
// Repair kinds, in the order they are tried: "dropped_unreferenced_vertices",
// "merged_duplicate_vertices", "triangulated_polygons", "removed_outlier_vertices",
// "dropped_degenerate_faces", "dropped_duplicate_faces", "dropped_components",
// "reoriented_faces", "split_nonmanifold_vertices", "filled_holes".
// Error codes: "mesh_no_faces" (vertices only), "mesh_too_many_vertices",
// "mesh_coordinates_not_finite", "mesh_index_out_of_range", "mesh_not_manifold",
// "mesh_not_orientable", "mesh_open", "mesh_no_area".
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/base/analysis_deadline.h"
#include "core/base/result.h"
#include "core/mesh/hole_cap.h"
#include "core/mesh/mesh.h"
#include "core/mesh/repair.h"

namespace reebdex {

struct CleanOptions {
  std::size_t max_vertices = 2'000'000;
  // A hole is filled only if a cap of its perimeter (estimated as perimeter^2 / (4 pi), the area
  // of a flat disk with that perimeter) is at most this fraction of the surface area.
  double max_hole_area_fraction = 0.3;
};

struct CleanMesh {
  TriangleMesh mesh;
  std::vector<Repair> repairs;
  int genus = 0;
  int euler_characteristic = 0;
  // The share of the surface's area in the connected components that were dropped (0 if none
  // was): what the pipeline's auto repair mode judges whether a real part was lost by.
  double dropped_area_fraction = 0;
  // The holes filled (vertex ids of the mesh, the file's units): what a partial search's analysis
  // leaves out as the cut (AnalysisOptions::holes_are_cuts).
  std::vector<HoleCap> caps;
};

// Positions come back in the soup's units (cleaning itself works on them scaled by a power of two).
// Deterministic: the same soup always gives the same mesh, vertex order and repairs. Surviving
// vertices keep their relative order; vertices added by repairs come after them.
// The deadline is checked between the repair steps (each under half a second on 2M vertices).
Result<CleanMesh> clean_mesh(const PolygonSoup& soup, const CleanOptions& options = {},
                             const AnalysisDeadline& deadline = {});

}  // namespace reebdex
