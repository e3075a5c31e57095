// How much geometry a scene file may place, relative to its size: a mesh placed by many nodes
// (glTF, Collada, FBX instancing; 3MF components) costs the file a few bytes per placement but
// the analysis its whole size again each time (a 163 kB GLB placing one mesh 3,000 times would be
// a 1.93M-vertex analysis). Checked on the counts before any vertex is copied.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "core/base/result.h"

namespace reebdex {

// A vertex stored without instancing costs at least 12 bytes (three floats), 2 to 6 with Draco:
// one placed vertex per byte of the file leaves room for real instancing, and small files may
// place the floor's worth whatever their size.
constexpr std::uint64_t kMinPlacedVertices = 200'000;
constexpr std::uint64_t kPlacedVerticesPerInputByte = 1;
constexpr std::uint64_t kMinPlacedTriangles = 400'000;
constexpr std::uint64_t kPlacedTrianglesPerInputByte = 2;

// The most vertices and triangles a file of `input_bytes` may place.
std::uint64_t placed_vertex_bound(std::size_t input_bytes);
std::uint64_t placed_triangle_bound(std::size_t input_bytes);

// "mesh_expansion_limit" when the placed vertices or triangles are over the bound.
std::optional<Error> check_placed_geometry(std::uint64_t vertices, std::uint64_t triangles,
                                           std::size_t input_bytes);

}  // namespace reebdex
