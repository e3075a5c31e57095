#include "support/hostile_gltf.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "support/asset_files.h"

namespace reebdex::testing {
namespace {

using nlohmann::json;

void put_float(std::string& out, float value) {
  char bytes[4];
  std::memcpy(bytes, &value, 4);
  out.append(bytes, 4);
}

}  // namespace

std::string triangle_buffer() {
  std::string out;
  for (float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put_float(out, c);
  return out;
}

json triangle_gltf() {
  GltfScene scene;
  scene.primitives.push_back({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}, 4});
  return json::parse(gltf_text(scene));
}

std::string gltf_naming(const std::string& uri) {
  json root = triangle_gltf();
  root["buffers"][0]["uri"] = uri;
  return root.dump();
}

std::string glb_naming(const std::string& uri) {
  json root = triangle_gltf();
  root["buffers"] = {{{"byteLength", 4}}, {{"byteLength", 36}, {"uri", uri}}};
  root["bufferViews"][0]["buffer"] = 1;
  return glb_container(root.dump(), std::string(4, '\0'));
}

std::string glb_instancing(int vertices, int instances) {
  GltfScene scene;
  GltfPrimitive fan;
  for (int i = 0; i < vertices; ++i) {
    const double a = 2 * M_PI * i / vertices;
    fan.positions.push_back({std::cos(a), std::sin(a), 0});
  }
  for (int i = 1; i + 1 < vertices; ++i)
    for (int k : {0, i, i + 1}) fan.indices.push_back(unsigned(k));
  scene.primitives.push_back(fan);
  GltfParts parts = gltf_parts(scene);
  json root = json::parse(parts.json_without_uri);
  json nodes = json::array(), children = json::array();
  for (int i = 0; i < instances; ++i) {
    nodes.push_back({{"mesh", 0}, {"translation", {3.0 * i, 0, 0}}});
    children.push_back(i);
  }
  root["nodes"] = nodes;
  root["scenes"] = {{{"nodes", children}}};
  return glb_container(root.dump(), parts.buffer);
}

}  // namespace reebdex::testing
