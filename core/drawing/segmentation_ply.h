// A drawing of the Reeb charts: the mesh cut along the chart boundaries (each triangle piece as
// its own polygon), one colour per chart, feature points marked by small white octahedra.
// ASCII PLY with per-vertex colours, which every mesh viewer shows.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/drawing/chart_colour.h"
#include "core/mesh/mesh.h"
#include "core/reeb/chart_partition.h"

namespace reebdex {

std::string segmentation_ply(const TriangleMesh& mesh, std::span<const double> f,
                             const ChartPartition& partition, std::span<const int> feature_vertices,
                             double marker_size);

}  // namespace reebdex
