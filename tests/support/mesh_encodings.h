// A triangle mesh written in each file format the readers take (OFF comes from core's
// off_text), for tests that upload the same shape as OBJ, PLY or STL, ASCII or binary.
#pragma once

#include <string>

#include "core/mesh/mesh.h"

namespace reebdex::testing {

std::string obj_text(const TriangleMesh& mesh);
std::string ply_ascii(const TriangleMesh& mesh);
// binary_little_endian: float x y z; list uchar int vertex_indices.
std::string ply_binary(const TriangleMesh& mesh);
std::string stl_ascii(const TriangleMesh& mesh);
// An 80-byte header, the triangle count, then 50 bytes a triangle (normal, 3 corners, 0).
std::string stl_binary(const TriangleMesh& mesh);
// As a reader would give it back: the same positions, one polygon per triangle.
PolygonSoup soup_of(const TriangleMesh& mesh);

}  // namespace reebdex::testing
