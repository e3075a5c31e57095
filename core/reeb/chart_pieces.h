// The mesh cut along the Reeb charts' boundaries: every triangle split by the level curves that
// cross it into convex pieces, each with the chart it belongs to. What the drawings of the charts
// (segmentation_ply, segmentation_svg) are made of.
#pragma once

#include <span>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/reeb/chart_partition.h"

namespace reebdex {

struct ChartPiece {
  std::vector<Vec3> corners;  // a convex polygon, in the triangle's orientation
  int chart = 0;
  int triangle = 0;
};

std::vector<ChartPiece> chart_pieces(const TriangleMesh& mesh, std::span<const double> f,
                                     const ChartPartition& partition);

}  // namespace reebdex
