// The reader process's side of reading 3MF: lib3mf 1.8 parses the package and every mesh object
// the build items place (through components, at any depth up to 32) is collected with its
// transforms applied. Chosen over Assimp's 3MF importer, which crashes on real files
// (docs/choices.md, Asset formats). Runs only in the reader process, like import_asset.
#pragma once

#include <cstddef>
#include <string_view>

#include "core/base/result.h"
#include "core/reading/asset_import.h"

namespace reebdex {

// Errors: "mesh_parse_error" (lib3mf refused the package), "mesh_empty" (no triangles),
// "mesh_too_many_vertices", "mesh_too_many_faces", "mesh_reader_limit" (memory).
Result<AssetGeometry> import_3mf(std::string_view bytes, std::size_t max_vertices,
                                 std::size_t max_faces);

}  // namespace reebdex
