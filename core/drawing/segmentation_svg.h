// A picture of the Reeb charts without a 3D viewer: the mesh cut along the chart boundaries,
// each piece filled with its chart's colour and shaded by how squarely it faces the viewer,
// projected orthographically along the bounding box's thinnest axis (upright shapes are seen from
// the front) and painted back to front. Feature points are white dots.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/reeb/chart_partition.h"
#include "core/reeb/chart_pieces.h"

namespace reebdex {

struct SegmentationView {
  int forward = 2, up = 1, right = 0;  // the axes (0 x, 1 y, 2 z) the picture is made along
};

// Along the thinnest extent, with the longest one upwards.
SegmentationView segmentation_view(const TriangleMesh& mesh);

// Indices of `pieces` from the farthest from the viewer to the nearest (by mean corner depth). The
// viewer sits on the side of right x up, so that the picture is not mirrored.
std::vector<std::size_t> painting_order(const std::vector<ChartPiece>& pieces,
                                        SegmentationView view);

// A 600-unit square SVG document, starting with "<svg" and ending with "</svg>".
std::string segmentation_svg(const TriangleMesh& mesh, std::span<const double> f,
                             const ChartPartition& partition, std::span<const int> feature_vertices,
                             const std::string& title);

}  // namespace reebdex
