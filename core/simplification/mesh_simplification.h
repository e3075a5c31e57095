// Simplification of a triangle mesh to about a target vertex count: quadric edge collapses
// (meshoptimizer's meshopt_simplify), then the folds those collapses can leave (faces back to back
// on the same three vertices, edges with more than two faces) are removed, so that what is left
// goes through clean_mesh like a file's mesh. Why meshoptimizer, with the measurements:
// docs/choices.md, "Simplification". Used by the pipeline for meshes over the analysis budget
// (docs/pipeline.md, "Simplification") and by anything else that makes large meshes.
#pragma once

#include <cstddef>
#include <string>

#include "core/base/analysis_deadline.h"
#include "core/mesh/mesh.h"

namespace reebdex {

struct SimplifiedMesh {
  // Vertices are a subset of the input's, in their input order (no vertex moves: collapses go
  // to an end of the edge). Not necessarily closed: a removed fold leaves a small hole.
  TriangleMesh mesh;
  int removed_fold_faces = 0;
  double relative_error = 0;  // meshoptimizer's, relative to the mesh's extent
};

struct SimplifyOptions {
  // A mesh with more faces is simplified in parts of about part_faces faces (runs of a spatial
  // sort), each with its border kept, to part_headroom times its share of the target, on up to
  // `threads` threads; then the whole to the target, borders included (mesh_simplification.cpp).
  std::size_t parts_above_faces = 1'000'000;
  std::size_t part_faces = 32'768;
  double part_headroom = 2;
  int threads = 1;  // 0: the machine's cores; the result does not depend on it
  // Checked after each part on the calling thread (its hook may answer on that thread only):
  // once passed, simplify_mesh returns early with a mesh that means nothing. meshoptimizer
  // cannot be interrupted, so a part is the longest stretch without a check.
  const AnalysisDeadline* deadline = nullptr;
};

// To about `target_vertices` vertices (a few more when the collapses that remain would fold the
// surface). A mesh with at most that many vertices comes back unchanged. Deterministic. Check
// the deadline after, if one is given.
// Positions are given to meshoptimizer in single precision, relative to the bounding box's
// centre; the vertices kept keep their double positions. May throw std::bad_alloc.
SimplifiedMesh simplify_mesh(const TriangleMesh& mesh, int target_vertices,
                             const SimplifyOptions& options = {});

// The repair message: "from N to M vertices (...)".
std::string simplification_message(int from_vertices, const SimplifiedMesh& simplified);

}  // namespace reebdex
