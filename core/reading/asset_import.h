// The reader process's side of reading glTF/GLB, 3MF, Collada and FBX: Assimp parses the bytes
// (lib3mf a 3MF, threemf_import.h) and every triangle of every mesh the node tree places is
// collected, with the node transforms applied. Runs only in the reader process (reader/main.cpp):
// Assimp is never trusted with hostile bytes in the daemon's own process.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/reading/mesh_format.h"

namespace reebdex {

struct AssetGeometry {
  std::vector<double> positions;         // x, y, z per vertex, in the scene's root frame
  std::vector<std::uint32_t> triangles;  // three vertex indices per triangle
  std::uint64_t points = 0;              // point primitives left out
  std::uint64_t lines = 0;               // line segments left out
};

// Errors: "mesh_parse_error" (Assimp's message), "mesh_reader_limit" (the reader's memory limit),
// "mesh_empty" (no meshes), "mesh_no_faces" (only points and lines), "mesh_too_many_vertices",
// "mesh_too_many_faces", "mesh_expansion_limit" (placed_geometry_bound.h; all counted before
// anything is copied). Assimp opens no file (no_file_io_system.h).
Result<AssetGeometry> import_asset(std::string_view bytes, MeshFormat format,
                                   std::size_t max_vertices, std::size_t max_faces);

}  // namespace reebdex
