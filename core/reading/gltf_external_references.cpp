#include "core/reading/gltf_external_references.h"

#include <string>

#include "core/reading/gltf_data_uri.h"

namespace reebdex {
namespace {

using nlohmann::json;

Error external_buffer(const std::string& uri) {
  return make_error("mesh_buffer_missing",
                    "the glTF buffer \"" + uri +
                        "\" is a separate file, which was not sent: upload a .glb, a .gltf whose "
                        "buffers are data: URIs, or a multipart upload with the buffer as another "
                        "part named by its uri");
}

Error external_resource(const std::string& where, const std::string& uri) {
  return make_error("mesh_external_reference",
                    "the glTF's " + where + " names \"" + uri +
                        "\", a separate file or address: a file is read from its own bytes only; "
                        "embed it as a data: URI or in the GLB's BIN chunk, or leave it out");
}

// Every "uri" below `value`, `where` naming the member for messages.
std::optional<Error> check_uris(const json& value, const std::string& where, bool in_buffers) {
  if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i)
      if (auto e = check_uris(value[i], where + "[" + std::to_string(i) + "]", in_buffers))
        return e;
    return std::nullopt;
  }
  if (!value.is_object()) return std::nullopt;
  for (auto it = value.begin(); it != value.end(); ++it) {
    const std::string member = where.empty() ? it.key() : where + "." + it.key();
    if (it.key() != "uri") {
      if (auto e = check_uris(*it, member, where.empty() && it.key() == "buffers")) return e;
      continue;
    }
    if (!it->is_string())
      return make_error("mesh_parse_error", "the glTF's " + member + " is not a string");
    const std::string& uri = it->get_ref<const std::string&>();
    if (parse_gltf_data_uri(uri)) continue;
    const std::string shown = uri.substr(0, 200);
    if (uri.substr(0, 5) == "data:")
      return make_error("mesh_parse_error", "the glTF's " + member +
                                                " is a data: URI of a form not read (a header of "
                                                "printable ASCII up to a ',', at most 100 bytes)");
    return in_buffers ? external_buffer(shown) : external_resource(member, shown);
  }
  return std::nullopt;
}

}  // namespace

std::optional<Error> refuse_gltf_external_references(const json& root, bool glb) {
  if (glb) {
    const auto buffers = root.find("buffers");
    if (buffers != root.end() && buffers->is_array() && !buffers->empty() &&
        (*buffers)[0].is_object() && (*buffers)[0].contains("uri"))
      return make_error("mesh_parse_error",
                        "the GLB's first buffer has a uri: it must be the BIN chunk, without one");
  }
  return check_uris(root, "", false);
}

}  // namespace reebdex
