// A drawing of the Reeb charts: the mesh cut along the chart boundaries (each triangle piece as
// its own polygon), one colour per chart, feature points marked by small white octahedra.
// ASCII PLY with per-vertex colours, which every mesh viewer shows.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/chart_colour.h"
#include "core/chart_partition.h"
#include "core/mesh.h"

namespace reebdex {

std::string segmentation_ply(const TriangleMesh& mesh, std::span<const double> f,
                             const ChartPartition& partition, std::span<const int> feature_vertices,
                             double marker_size);

}  // namespace reebdex
