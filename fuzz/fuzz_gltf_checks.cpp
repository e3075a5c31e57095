// libFuzzer target: the checks every glTF, GLB and Collada file passes in the daemon before any
// library sees it (core/reading/gltf_preflight.h, collada_references.h), and the embedding of a
// .gltf's buffer files (gltf_buffers.h), on arbitrary bytes. The first byte picks the mode
// (.gltf, GLB, Collada), the rest is the file. Besides the sanitizers: only documented codes,
// and a .gltf that passes names no uri but data: ones, as an independent walk of its JSON sees
// it (a differential between our parse and the check would show here), and is embedded as is.
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "core/reading/collada_references.h"
#include "core/reading/gltf_buffers.h"
#include "core/reading/gltf_preflight.h"
#include "fuzz/fuzz_contract.h"

namespace {

using nlohmann::json;
using reebdex::fuzz_require;
using reebdex::is_one_of;

bool only_data_uris(const json& value) {
  if (value.is_array()) {
    for (const json& item : value)
      if (!only_data_uris(item)) return false;
    return true;
  }
  if (!value.is_object()) return true;
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (it.key() == "uri" &&
        (!it->is_string() || it->get_ref<const std::string&>().rfind("data:", 0) != 0))
      return false;
    if (!only_data_uris(*it)) return false;
  }
  return true;
}

void check_gltf(std::string_view bytes, bool glb) {
  const auto refused = reebdex::check_gltf_before_reading(bytes, glb);
  if (refused) {
    fuzz_require(is_one_of(refused->code,
                           {"mesh_parse_error", "mesh_buffer_missing", "mesh_external_reference",
                            "mesh_index_out_of_range", "mesh_expansion_limit"}),
                 "the glTF checks fail only with their documented codes");
    fuzz_require(!refused->message.empty(), "every refusal has a message");
    return;
  }
  if (glb) return;
  const json root = json::parse(bytes.begin(), bytes.end(), nullptr, false);
  fuzz_require(root.is_object(), "a .gltf that passes is a JSON object");
  fuzz_require(only_data_uris(root), "a .gltf that passes names no uri but data: ones");
}

void check_embedding(std::string_view bytes) {
  std::set<std::string> loaded;
  const auto embedded = reebdex::embed_gltf_buffers(
      bytes, [&](const std::string& uri) -> reebdex::Result<std::string> {
        fuzz_require(loaded.insert(uri).second, "each buffer file is loaded once");
        if (uri.size() % 2) return reebdex::make_error("mesh_buffer_missing", "not there");
        return std::string(uri.size(), '\1');
      });
  if (!embedded)
    fuzz_require(is_one_of(embedded.error().code,
                           {"mesh_parse_error", "mesh_buffer_missing", "mesh_expansion_limit"}),
                 "embedding fails only with its documented codes");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 3) {
    case 0:
      check_gltf(bytes, false);
      check_embedding(bytes);
      break;
    case 1:
      check_gltf(bytes, true);
      break;
    default:
      if (const auto refused = reebdex::refuse_collada_external_references(bytes))
        fuzz_require(refused->code == "mesh_external_reference",
                     "Collada refusals have their code");
      break;
  }
  return 0;
}
