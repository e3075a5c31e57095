// A watertight wrap of what cleaning cannot mend: a polygon soup (non-manifold edges, large
// holes, many separate or overlapping parts) becomes the outer surface of its offset by about a
// voxel, a closed surface that clean_mesh then accepts. Built on OpenVDB: the soup's unsigned
// distance field in a narrow band, the exterior flood-filled so that only outer shells remain,
// and the iso-surface meshed (docs/pipeline.md, "Wrapping").
//
// Repair kinds: "wrapped" (the resolution, the voxel size and the deviation), and
// "dropped_components" when the wrap has several separate shells (pieces farther apart than
// twice the offset): the largest by area is kept.
// Error codes: "mesh_no_area" (no triangle spans a box), "wrap_failed" (nothing to mesh),
// "out_of_memory", and the deadline's.
#pragma once

#include <vector>

#include "core/base/analysis_deadline.h"
#include "core/base/result.h"
#include "core/mesh/mesh.h"
#include "core/mesh/repair.h"

namespace reebdex {

struct WrapOptions {
  // Voxels across the bounding box's diagonal: the wrap's detail, and its size (a sphere's wrap
  // has about 0.9 * (resolution / sqrt 3)^2 vertices).
  int resolution = 64;
  // The iso level, in voxels: the wrap lies this far outside the input surface. Pieces closer
  // than twice this merge, holes narrower than twice this close.
  double offset_voxels = 1.0;
  // volumeToMesh's adaptivity (0: a polygon per voxel crossing; up to 1: merged on flat parts).
  double adaptivity = 0.0;
};

// Distances relative to the bounding box's diagonal of the input.
struct WrapDeviation {
  double wrap_to_input_max = 0, wrap_to_input_mean = 0;  // over the wrap's vertices
  // Over the input's vertices and face centroids (sampled), by fast sweeping over the voxels
  // (within a fraction of a voxel): parts hidden inside the wrap, such as a car's seats, are
  // far from it, however deep.
  double input_to_wrap_max = 0, input_to_wrap_mean = 0;
};

struct WrappedMesh {
  TriangleMesh mesh;  // closed and outward oriented, in the soup's units; not yet cleaned
  std::vector<Repair> repairs;
  double diagonal = 0;    // of the input's bounding box (referenced vertices)
  double voxel_size = 0;  // diagonal / resolution
  WrapDeviation deviation;
  int dropped_shells = 0;
  double dropped_area_fraction = 0;  // of the wrap's area, in the dropped shells
};

// Deterministic: the same soup and options give the same mesh. The soup's indices must be valid
// (validate_soup).
Result<WrappedMesh> wrap_soup(const PolygonSoup& soup, const WrapOptions& options = {},
                              const AnalysisDeadline& deadline = {});

}  // namespace reebdex
