// The surface of a box cut along given grid lines, as CAD exporters triangulate one: every side a
// tensor grid over its two axes' coordinates, each cell split into two triangles. Closed, with
// counter-clockwise triangles seen from outside.
#pragma once

#include <vector>

#include "core/mesh/mesh.h"

namespace reebdex::shapes {

// Coordinates increasing along each axis, at least two per axis; the box runs from the first to
// the last of each.
TriangleMesh grid_box(const std::vector<double>& xs, const std::vector<double>& ys,
                      const std::vector<double>& zs);

}  // namespace reebdex::shapes
