#include "core/reading/gltf_reordering.h"

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

namespace reebdex {
namespace {

std::uint32_t u32_at(std::string_view bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(char(v >> (8 * i) & 0xff));
}

}  // namespace

std::string gltf_with_asset_first(std::string_view gltf) {
  using nlohmann::ordered_json;
  const ordered_json root = ordered_json::parse(gltf.begin(), gltf.end(), nullptr, false);
  if (!root.is_object() || !root.contains("asset")) return std::string(gltf);
  ordered_json out = ordered_json::object();
  out["asset"] = root["asset"];
  for (auto it = root.begin(); it != root.end(); ++it)
    if (it.key() != "asset") out[it.key()] = it.value();
  return out.dump();
}

std::string glb_with_asset_first(std::string_view glb) {
  // Header: "glTF", version, length; then chunks of (length, type, data), JSON first.
  if (glb.size() < 20 || glb.substr(0, 4) != "glTF" || glb.substr(16, 4) != "JSON")
    return std::string(glb);
  const std::uint32_t json_length = u32_at(glb, 12);
  if (json_length > glb.size() - 20) return std::string(glb);
  std::string json = gltf_with_asset_first(glb.substr(20, json_length));
  while (json.size() % 4) json.push_back(' ');
  const std::string_view rest = glb.substr(20 + json_length);
  std::string out(glb.substr(0, 8));
  put_u32(out, std::uint32_t(20 + json.size() + rest.size()));
  put_u32(out, std::uint32_t(json.size()));
  out += "JSON";
  out += json;
  out += rest;
  return out;
}

}  // namespace reebdex
