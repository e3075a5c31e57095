// What a .gltf or .glb must pass before any library sees its bytes, in the daemon's own process:
// its JSON parsed strictly (gltf_json.h), glTF 2.0, no external resource named
// (gltf_external_references.h), every accessor within its buffers (gltf_accessor_bounds.h).
#pragma once

#include <optional>
#include <string_view>

#include "core/base/result.h"

namespace reebdex {

// `glb`: the bytes are a GLB container, else a .gltf's JSON text. The errors of the files above,
// and "mesh_parse_error" for a file without an "asset" of version 2.x.
std::optional<Error> check_gltf_before_reading(std::string_view bytes, bool glb);

}  // namespace reebdex
