// Writing meshes out (OFF text) and refining them (midpoint subdivision), for benchmarks and tools.
#pragma once

#include <string>

#include "core/mesh/mesh.h"

namespace reebdex {

std::string off_text(const TriangleMesh& mesh);

// Splits every triangle into four at its edge midpoints (positions are not smoothed).
TriangleMesh midpoint_subdivision(const TriangleMesh& mesh);

}  // namespace reebdex
