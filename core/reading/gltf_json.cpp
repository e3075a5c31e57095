#include "core/reading/gltf_json.h"

#include <set>
#include <string>
#include <vector>

#include "core/base/json_nesting_depth.h"

namespace reebdex {
namespace {

using nlohmann::json;

Error parse_error(const std::string& why) {
  return make_error("mesh_parse_error", "the glTF JSON " + why);
}

std::uint32_t u32_at(std::string_view bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

// What the parse callback saw besides the DOM: the keys of each object still open, and how many
// values were parsed.
struct Strictness {
  std::vector<std::set<std::string>> open_objects;
  std::size_t values = 0;
  std::optional<std::string> duplicate_key;
  bool too_many = false;
};

}  // namespace

Result<json> parse_gltf_json(std::string_view text) {
  if (json_nesting_depth(text) > kMaxGltfJsonDepth)
    return parse_error("nests arrays and objects deeper than " + std::to_string(kMaxGltfJsonDepth) +
                       " levels");
  // nlohmann's lexer takes a NUL byte for the end of the input, and JSON never holds one.
  if (text.find('\0') != std::string_view::npos) return parse_error("holds a NUL byte");
  Strictness seen;
  const json::parser_callback_t callback = [&seen](int, json::parse_event_t event, json& parsed) {
    // Past the cap every value is discarded: the DOM stops growing, and the parse is refused.
    if (seen.too_many || ++seen.values > kMaxGltfJsonValues) {
      seen.too_many = true;
      return false;
    }
    switch (event) {
      case json::parse_event_t::object_start:
        seen.open_objects.emplace_back();
        break;
      case json::parse_event_t::object_end:
        if (!seen.open_objects.empty()) seen.open_objects.pop_back();
        break;
      case json::parse_event_t::key:
        if (!seen.open_objects.empty() &&
            !seen.open_objects.back().insert(parsed.get<std::string>()).second &&
            !seen.duplicate_key)
          seen.duplicate_key = parsed.get<std::string>();
        break;
      default:
        break;
    }
    return true;
  };
  json root = json::parse(text.begin(), text.end(), callback, /*allow_exceptions=*/false);
  if (seen.too_many)
    return parse_error("has more than " + std::to_string(kMaxGltfJsonValues) + " values");
  if (root.is_discarded())
    return parse_error(
        "is not valid JSON (invalid UTF-8, a comment, a syntax error or bytes after the end)");
  if (seen.duplicate_key)
    return parse_error("has the key \"" + *seen.duplicate_key + "\" twice in one object");
  if (!root.is_object()) return parse_error("is not an object");
  return root;
}

Result<GlbChunks> split_glb(std::string_view glb) {
  // Header: "glTF", version, length; then chunks of (length, type, data), JSON first.
  if (glb.size() < 20 || glb.substr(0, 4) != "glTF")
    return make_error("mesh_parse_error", "not a GLB file (no \"glTF\" header)");
  if (u32_at(glb, 4) != 2)
    return make_error("mesh_parse_error", "only GLB version 2 (glTF 2.0) is read");
  if (glb.substr(16, 4) != "JSON")
    return make_error("mesh_parse_error", "the GLB's first chunk is not its JSON");
  const std::uint32_t json_length = u32_at(glb, 12);
  if (json_length > glb.size() - 20)
    return make_error("mesh_parse_error", "the GLB's JSON chunk is longer than the file");
  GlbChunks chunks{glb.substr(20, json_length), std::nullopt};
  const std::string_view rest = glb.substr(20 + json_length);
  if (rest.size() < 8) return chunks;
  if (rest.substr(4, 4) != std::string_view("BIN\0", 4))
    return make_error("mesh_parse_error", "the GLB's second chunk is not BIN");
  const std::uint32_t bin_length = u32_at(rest, 0);
  if (bin_length > rest.size() - 8)
    return make_error("mesh_parse_error", "the GLB's BIN chunk is longer than the file");
  chunks.bin = rest.substr(8, bin_length);
  return chunks;
}

}  // namespace reebdex
