#include "support/asset_files.h"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>

namespace reebdex::testing {
namespace {

using nlohmann::json;

template <class T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

void pad4(std::string& out, char with) {
  while (out.size() % 4) out.push_back(with);
}

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = 0;
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    for (std::size_t k = 0; k < 3; ++k)
      v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k)
      out.push_back(k <= n ? digits[(v >> (18 - 6 * k)) & 63] : '=');
  }
  return out;
}

}  // namespace

GltfParts gltf_parts(const GltfScene& scene) {
  GltfParts parts;
  json accessors = json::array(), views = json::array(), primitives = json::array();
  for (const GltfPrimitive& p : scene.primitives) {
    Vec3 lo = p.positions.at(0), hi = lo;
    const std::size_t offset = parts.buffer.size();
    for (Vec3 v : p.positions) {
      for (double c : {v.x, v.y, v.z}) put(parts.buffer, float(c));
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
    }
    views.push_back(
        {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", parts.buffer.size() - offset}});
    accessors.push_back({{"bufferView", views.size() - 1},
                         {"componentType", 5126},
                         {"count", p.positions.size()},
                         {"type", "VEC3"},
                         {"min", {lo.x, lo.y, lo.z}},
                         {"max", {hi.x, hi.y, hi.z}}});
    json primitive = {{"attributes", {{"POSITION", accessors.size() - 1}}}, {"mode", p.mode}};
    if (!p.indices.empty()) {
      const std::size_t at = parts.buffer.size();
      for (unsigned i : p.indices) put(parts.buffer, std::uint32_t(i));
      views.push_back(
          {{"buffer", 0}, {"byteOffset", at}, {"byteLength", parts.buffer.size() - at}});
      accessors.push_back({{"bufferView", views.size() - 1},
                           {"componentType", 5125},
                           {"count", p.indices.size()},
                           {"type", "SCALAR"}});
      primitive["indices"] = accessors.size() - 1;
    }
    primitives.push_back(primitive);
  }
  json root = {
      {"asset", {{"version", "2.0"}, {"generator", "reebdex tests"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes",
       {{{"mesh", 0},
         {"translation", {scene.translation.x, scene.translation.y, scene.translation.z}},
         {"scale", {scene.scale.x, scene.scale.y, scene.scale.z}}}}},
      {"meshes", {{{"primitives", primitives}}}},
      {"accessors", accessors},
      {"bufferViews", views},
      {"buffers", {{{"byteLength", parts.buffer.size()}}}},
  };
  parts.json_without_uri = root.dump();
  return parts;
}

std::string gltf_text(const GltfScene& scene, const std::string& uri) {
  GltfParts parts = gltf_parts(scene);
  json root = json::parse(parts.json_without_uri);
  root["buffers"][0]["uri"] =
      uri.empty() ? "data:application/octet-stream;base64," + base64(parts.buffer) : uri;
  return root.dump(1);
}

std::string glb_bytes(const GltfScene& scene) {
  GltfParts parts = gltf_parts(scene);
  return glb_container(parts.json_without_uri, parts.buffer);
}

std::string glb_container(std::string json_chunk, std::string bin) {
  pad4(json_chunk, ' ');
  pad4(bin, '\0');
  std::string out = "glTF";
  put(out, std::uint32_t(2));
  put(out, std::uint32_t(12 + 8 + json_chunk.size() + 8 + bin.size()));
  put(out, std::uint32_t(json_chunk.size()));
  out += "JSON" + json_chunk;
  put(out, std::uint32_t(bin.size()));
  out += std::string("BIN\0", 4) + bin;
  return out;
}

std::string gltf_with_huge_sparse_accessor() {
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"mode":4}]}],"accessors":[{"componentType":5126,"count":400000000,"type":"VEC3","min":[0,0,0],"max":[1,1,0],"sparse":{"count":1,"indices":{"bufferView":0,"componentType":5125},"values":{"bufferView":0}}}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36}],"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
}

std::string stored_zip(const std::vector<std::pair<std::string, std::string>>& entries) {
  std::string out, directory;
  for (const auto& [name, data] : entries) {
    const auto crc =
        std::uint32_t(crc32(0, reinterpret_cast<const Bytef*>(data.data()), uInt(data.size())));
    const auto offset = std::uint32_t(out.size());
    auto header = [&](std::string& to, bool central) {
      put(to, std::uint32_t(central ? 0x02014b50 : 0x04034b50));
      if (central) put(to, std::uint16_t(20));  // made by
      put(to, std::uint16_t(20));               // version needed
      put(to, std::uint16_t(0));                // flags
      put(to, std::uint16_t(0));                // stored
      put(to, std::uint16_t(0));                // time
      put(to, std::uint16_t(0x21));             // date: 1980-01-01
      put(to, crc);
      put(to, std::uint32_t(data.size()));
      put(to, std::uint32_t(data.size()));
      put(to, std::uint16_t(name.size()));
      put(to, std::uint16_t(0));  // extra
      if (central) {
        put(to, std::uint16_t(0));  // comment
        put(to, std::uint16_t(0));  // disk
        put(to, std::uint16_t(0));  // internal attributes
        put(to, std::uint32_t(0));  // external attributes
        put(to, offset);
      }
      to += name;
    };
    header(out, false);
    out += data;
    header(directory, true);
  }
  const auto directory_at = std::uint32_t(out.size());
  out += directory;
  put(out, std::uint32_t(0x06054b50));
  put(out, std::uint16_t(0));
  put(out, std::uint16_t(0));
  put(out, std::uint16_t(entries.size()));
  put(out, std::uint16_t(entries.size()));
  put(out, std::uint32_t(directory.size()));
  put(out, directory_at);
  put(out, std::uint16_t(0));
  return out;
}

std::string threemf_bytes(const std::vector<TriangleMesh>& objects,
                          const std::string& last_item_attributes) {
  std::ostringstream model;
  model.precision(17);
  model << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<model unit=\"millimeter\" "
           "xml:lang=\"en-US\" "
           "xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">\n<resources>\n";
  for (std::size_t i = 0; i < objects.size(); ++i) {
    model << "<object id=\"" << i + 1 << "\" type=\"model\"><mesh><vertices>\n";
    for (Vec3 p : objects[i].positions)
      model << "<vertex x=\"" << p.x << "\" y=\"" << p.y << "\" z=\"" << p.z << "\"/>\n";
    model << "</vertices><triangles>\n";
    for (const Triangle& t : objects[i].triangles)
      model << "<triangle v1=\"" << t[0] << "\" v2=\"" << t[1] << "\" v3=\"" << t[2] << "\"/>\n";
    model << "</triangles></mesh></object>\n";
  }
  model << "</resources>\n<build>\n";
  for (std::size_t i = 0; i < objects.size(); ++i)
    model << "<item objectid=\"" << i + 1 << "\" "
          << (i + 1 == objects.size() ? last_item_attributes : "") << "/>\n";
  model << "</build>\n</model>\n";
  return threemf_package(model.str());
}

std::string threemf_package(const std::string& model) {
  const std::string types =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Types "
      "xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\"><Default "
      "Extension=\"rels\" "
      "ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>"
      "<Default Extension=\"model\" "
      "ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/></Types>\n";
  const std::string rels =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Relationships "
      "xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\"><Relationship "
      "Target=\"/3D/3dmodel.model\" Id=\"rel0\" "
      "Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/></Relationships>\n";
  return stored_zip(
      {{"[Content_Types].xml", types}, {"_rels/.rels", rels}, {"3D/3dmodel.model", model}});
}

std::string threemf_component_tree(int levels) {
  std::string model =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<model unit=\"millimeter\" "
      "xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\"><resources>"
      "<object id=\"1\" type=\"model\"><mesh><vertices><vertex x=\"0\" y=\"0\" z=\"0\"/>"
      "<vertex x=\"1\" y=\"0\" z=\"0\"/><vertex x=\"0\" y=\"1\" z=\"0\"/></vertices>"
      "<triangles></triangles></mesh></object>";
  for (int id = 2; id <= levels + 1; ++id) {
    const std::string below = std::to_string(id - 1);
    model += "<object id=\"" + std::to_string(id) + "\" type=\"model\"><components>" +
             "<component objectid=\"" + below + "\"/><component objectid=\"" + below +
             "\"/></components></object>";
  }
  model +=
      "</resources><build><item objectid=\"" + std::to_string(levels + 1) + "\"/></build></model>";
  return threemf_package(model);
}

}  // namespace reebdex::testing
