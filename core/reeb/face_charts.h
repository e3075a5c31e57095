// One chart per triangle, for drawing: a triangle crossed by a chart boundary is split into
// pieces (ChartPartition), and a viewer that colours whole triangles takes the piece that holds
// the triangle's mean f. Boundaries are then exact to within one triangle.
#pragma once

#include <span>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/reeb/chart_partition.h"

namespace reebdex {

std::vector<int> face_charts(const TriangleMesh& mesh, std::span<const double> f,
                             const ChartPartition& partition);

}  // namespace reebdex
