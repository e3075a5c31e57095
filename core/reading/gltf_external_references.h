// No external resource is named by a glTF that reaches a reader: every "uri" member anywhere in
// the JSON (buffers, images, extensions) must be a data: URI Assimp reads as we do
// (gltf_data_uri.h). The reader could not open another file anyway (asset_import.cpp gives
// Assimp a file system that opens nothing); this refuses it first, with a reason.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "core/base/result.h"

namespace reebdex {

// Errors: "mesh_buffer_missing" (a buffer's uri that is not a data: URI, with the advice to send
// it), "mesh_external_reference" (any other uri that is not data:), "mesh_parse_error" (a uri
// that is not a string, a data: URI Assimp would misread, a GLB's first buffer with a uri: Assimp
// reads the BIN chunk there).
std::optional<Error> refuse_gltf_external_references(const nlohmann::json& root, bool glb);

}  // namespace reebdex
