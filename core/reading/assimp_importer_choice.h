// The one Assimp importer a format is read with. Assimp's ReadFile hands a file its named
// importer refuses (glTF 2's CanRead throws on an "asset" whose "profile" is not an object) to
// every other importer it has, by signature: a .gltf that passed gltf_preflight.h was then read
// by the Collada importer from a "<COLLADA" inside a JSON string, past the checks made for
// Collada, and any of Assimp's ~45 other parsers could be reached the same way. With every
// other importer unregistered, what was checked is what is parsed, or the read fails.
#pragma once

#include <assimp/Importer.hpp>
#include <optional>

#include "core/base/result.h"
#include "core/reading/mesh_format.h"

namespace reebdex {

// Leaves `importer` with the importer of `format` (glTF 2 for gltf and glb, not glTF 1; Collada;
// FBX) and no other. "internal_error" if this Assimp has none of that name.
std::optional<Error> keep_only_importer_of(Assimp::Importer& importer, MeshFormat format);

}  // namespace reebdex
