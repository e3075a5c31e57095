// A small picture of the Reeb charts as pixels, for thumbnails: the view, colours and shading of
// segmentation_svg (along the thinnest extent, each chart in its colour, darker where it turns
// away), each triangle in the chart of its mean f (face_charts, as the web page draws a mesh),
// drawn with a depth buffer instead of painted back to front, so that its size does not grow
// with the mesh's triangles. At thumbnail size a triangle is a pixel or two: splitting triangles
// at the charts' boundaries, as the SVG does, cost five times the time for no visible change.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/reeb/chart_partition.h"

namespace reebdex {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // row by row from the top, 4 bytes a pixel
};

// A size x size image, transparent where no chart covers it; the shape fills it but for a margin
// of size / 16 on its longer side.
RgbaImage chart_raster(const TriangleMesh& mesh, std::span<const double> f,
                       const ChartPartition& partition, int size);

}  // namespace reebdex
