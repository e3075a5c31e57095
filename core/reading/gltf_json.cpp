#include "core/reading/gltf_json.h"

#include <string>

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

// A first pass over the text that builds nothing: it counts, and stops at a cap. (nlohmann's
// parser callback cannot serve: with one, every object's end searches its parent for a discarded
// value, quadratic in an array of objects.)
class Counting : public nlohmann::json_sax<json> {
 public:
  std::size_t keys = 0;
  bool too_many = false;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return container(); }
  bool key(string_t&) override {
    ++keys;
    return value();
  }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return container(); }
  bool end_array() override { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }

 private:
  bool value() {
    too_many = too_many || ++values_ > kMaxGltfJsonValues;
    return !too_many;
  }
  bool container() {
    too_many = too_many || ++containers_ > kMaxGltfJsonContainers;
    return value();
  }
  std::size_t values_ = 0, containers_ = 0;
};

// The members of every object in the DOM: fewer than the keys read when a key came twice in one
// object (nlohmann kept the last).
std::size_t members(const json& value) {
  std::size_t n = value.is_object() ? value.size() : 0;
  if (value.is_structured())
    for (const json& item : value) n += members(item);
  return n;
}

}  // namespace

Result<json> parse_gltf_json(std::string_view text) {
  if (json_nesting_depth(text) > kMaxGltfJsonDepth)
    return parse_error("nests arrays and objects deeper than " + std::to_string(kMaxGltfJsonDepth) +
                       " levels");
  // nlohmann's lexer takes a NUL byte for the end of the input, and JSON never holds one.
  if (text.find('\0') != std::string_view::npos) return parse_error("holds a NUL byte");
  Counting counted;
  const bool valid = json::sax_parse(text.begin(), text.end(), &counted);
  if (counted.too_many)
    return parse_error("has more than " + std::to_string(kMaxGltfJsonValues) + " values or " +
                       std::to_string(kMaxGltfJsonContainers) + " arrays and objects");
  if (!valid)
    return parse_error(
        "is not valid JSON (invalid UTF-8, a comment, a syntax error or bytes after the end)");
  json root = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded()) return parse_error("is not valid JSON");
  if (members(root) != counted.keys) return parse_error("has a key twice in one object");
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
