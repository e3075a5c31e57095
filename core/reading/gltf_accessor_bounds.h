// The bounds of every buffer, bufferView and accessor of a glTF, checked by us before Assimp sees
// the file: Assimp 5.2 checks some of them loosely (an accessor against its component size times
// its count, not its stride; a sparse accessor's values and indices not at all, and writes where
// a sparse index points), so a file could make it read or write outside its buffers.
//
// Checked: each buffer's byteLength against the bytes it really holds (a data: URI's decoded
// length, a GLB's BIN chunk); each bufferView within its buffer; each accessor's componentType
// and type, and its last element within its bufferView (byteOffset + stride * (count - 1) +
// element size); a sparse accessor's count, its indices and values within their bufferViews
// (the index size both as declared and as Assimp reads it: the sparse object's own
// componentType, unsigned short by default), every sparse index below the accessor's count;
// the Draco extension's bufferView. Integers must be whole, non-negative and below 2^31 (Assimp
// reads them as int: -1 would become a huge size_t).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "core/base/result.h"

namespace reebdex {

// Accessors without a bufferView are zeros that Assimp allocates (Draco's decoded attributes,
// sparse accessors on zeros): their total size is bounded by the file's, at least this many
// bytes and this many times the file's length.
constexpr std::size_t kMinUnbackedAccessorBytes = std::size_t(16) << 20;
constexpr std::size_t kUnbackedAccessorBytesPerInputByte = 64;

// `bin` is a GLB's BIN chunk (`glb` true; none when it has none). Every "uri" must already be a
// data: URI (refuse_gltf_external_references). Errors: "mesh_parse_error" (a bound broken: the
// member named), "mesh_index_out_of_range" (a sparse index at or past its accessor's count),
// "mesh_expansion_limit" (accessors without a bufferView over the bound above).
std::optional<Error> check_gltf_accessor_bounds(const nlohmann::json& root, bool glb,
                                                std::optional<std::string_view> bin,
                                                std::size_t input_bytes);

}  // namespace reebdex
