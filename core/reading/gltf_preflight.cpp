#include "core/reading/gltf_preflight.h"

#include <string>

#include "core/reading/gltf_accessor_bounds.h"
#include "core/reading/gltf_external_references.h"
#include "core/reading/gltf_json.h"

namespace reebdex {
namespace {

using nlohmann::json;

// Assimp's glTF 2 importer wants "asset" with a version "2..."; without it Assimp would try its
// glTF 1 importer, or every other importer on the bytes, none of which these checks are for.
bool is_gltf2(const json& root) {
  const auto asset = root.find("asset");
  if (asset == root.end() || !asset->is_object()) return false;
  const auto version = asset->find("version");
  return version != asset->end() && version->is_string() &&
         version->get_ref<const std::string&>().rfind('2', 0) == 0;
}

}  // namespace

std::optional<Error> check_gltf_before_reading(std::string_view bytes, bool glb) {
  std::string_view text = bytes;
  std::optional<std::string_view> bin;
  if (glb) {
    Result<GlbChunks> chunks = split_glb(bytes);
    if (!chunks) return chunks.error();
    text = chunks->json;
    bin = chunks->bin;
  }
  Result<json> root = parse_gltf_json(text);
  if (!root) return root.error();
  if (!is_gltf2(*root))
    return make_error("mesh_parse_error",
                      "not a glTF 2.0 file (its \"asset\" has no version 2.x): only glTF 2.0 is "
                      "read");
  if (auto error = refuse_gltf_external_references(*root, glb)) return error;
  return check_gltf_accessor_bounds(*root, glb, bin, bytes.size());
}

}  // namespace reebdex
