// A glTF's JSON (a .gltf, or a GLB's JSON chunk) parsed as strictly as the checks made on it
// before any library sees the bytes (gltf_preflight.h): what our parser cannot read the same way
// as Assimp's rapidjson is refused, never passed on unchecked. Refused: text nesting deeper than
// kMaxGltfJsonDepth (checked by a scan before the parse: a DOM costs memory for every level),
// more values or containers than the caps below (the DOM stops growing there), invalid UTF-8,
// comments, bytes after the document, a NUL byte (nlohmann's lexer takes it for the end), a key
// twice in one object (nlohmann keeps the last, rapidjson finds the first), a root that is not an
// object.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "core/base/result.h"

namespace reebdex {

// Real glTF files nest fewer than 20 levels (root, meshes, a mesh, primitives, a primitive,
// extensions, an extension, attributes: 8).
constexpr int kMaxGltfJsonDepth = 64;
// Values of every kind (each key, number, string, array and object counts one), and arrays and
// objects among them: a scene of 100,000 nodes with matrices holds about 2 million values and
// 300,000 containers. The DOM of the worst text within both (empty objects, then small numbers)
// is about 200 MB, where 64 MiB of "{}," would have been 2 GB.
constexpr std::size_t kMaxGltfJsonValues = 4'000'000;
constexpr std::size_t kMaxGltfJsonContainers = 1'000'000;

// "mesh_parse_error" naming what is wrong.
Result<nlohmann::json> parse_gltf_json(std::string_view text);

// A GLB's chunks as Assimp reads them once glb_with_asset_first has rewritten the file
// (gltf_reordering.h): the BIN chunk's header right after the JSON chunk's declared length.
struct GlbChunks {
  std::string_view json;
  std::optional<std::string_view> bin;  // none when fewer than 8 bytes follow the JSON
};

// "mesh_parse_error" (not a GLB of version 2, a chunk longer than the file, a second chunk that
// is not BIN).
Result<GlbChunks> split_glb(std::string_view glb);

}  // namespace reebdex
