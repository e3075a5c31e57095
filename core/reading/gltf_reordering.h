// Assimp 5.2's glTF importer finds "no suitable reader" for some valid files of trimesh's (a GLB
// whose JSON chunk length is not a multiple of 4, "asset" after "buffers"): the JSON is
// rewritten with "asset" first, and a GLB's chunk padded to 4 bytes, before Assimp sees it. Runs
// in the reader's child.
#pragma once

#include <string>
#include <string_view>

namespace reebdex {

// The .gltf text with its top-level "asset" member first; the bytes unchanged if they are not
// a JSON object with an "asset" member.
std::string gltf_with_asset_first(std::string_view gltf);

// The same for the JSON chunk of a GLB (the container's lengths rewritten, the other chunks
// kept); the bytes unchanged if they are not a GLB with a JSON chunk.
std::string glb_with_asset_first(std::string_view glb);

}  // namespace reebdex
