// Feature points (paper §3, after Katz et al. and Tierny et al. 2006): the tips of prominent
// parts. v1, v2 approximate the ends of the geodesic diameter; a feature point is a vertex that is
// a local maximum, within a geodesic neighbourhood, of both f1 = d(v1, .) and f2 = d(v2, .).
#pragma once

#include <vector>

#include "core/base/analysis_deadline.h"
#include "core/geodesics/fast_marching.h"
#include "core/mesh/mesh.h"
#include "core/mesh/mesh_connectivity.h"

namespace reebdex {

struct FeaturePointOptions {
  // Neighbourhood radius as a fraction of the geodesic diameter; maxima closer than this are one.
  double radius_fraction = 0.1;
};

struct FeaturePoints {
  std::vector<int> vertices;  // v1 and v2 first, then the others by decreasing f1
  int diameter_start = -1, diameter_end = -1;
  double diameter = 0;
};

// Returns early, with points that mean nothing, once the deadline is reached: check it after.
FeaturePoints feature_points(const TriangleMesh& mesh, const MeshConnectivity& connectivity,
                             const FastMarchingSolver& solver, const FeaturePointOptions& options,
                             const AnalysisDeadline& deadline = {});

}  // namespace reebdex
