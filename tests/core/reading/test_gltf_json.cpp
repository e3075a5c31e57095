// A glTF's JSON is parsed with bounds: 8 MiB of '[' as a .gltf grew the daemon by
// ~616 MB in our own parse; now refused by the depth scan before any parse, as a .gltf, as a
// GLB's JSON chunk and as a .gltf whose buffers are embedded from other parts.
#include <gtest/gtest.h>

#include <chrono>

#include "core/reading/gltf_buffers.h"
#include "core/reading/gltf_json.h"
#include "core/reading/mesh_reader.h"
#include "support/asset_files.h"
#include "support/hostile_gltf.h"

namespace reebdex::testing {
namespace {

TEST(GltfJson, DeepNestingIsRefusedBeforeAnyParse) {
  const std::string deep(1'000'000, '[');
  const auto start = std::chrono::steady_clock::now();
  for (MeshFormat format : {MeshFormat::gltf, MeshFormat::glb}) {
    auto soup = read_mesh(format == MeshFormat::glb ? glb_container(deep, "") : deep, format);
    ASSERT_FALSE(soup);
    EXPECT_EQ(soup.error().code, "mesh_parse_error");
    EXPECT_NE(soup.error().message.find("deeper than 64"), std::string::npos)
        << soup.error().message;
  }
  auto embedded = embed_gltf_buffers(
      deep, [](const std::string&) -> Result<std::string> { return std::string("never asked"); });
  ASSERT_FALSE(embedded);
  EXPECT_EQ(embedded.error().code, "mesh_parse_error");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(GltfJson, RealNestingParses) {
  auto root = parse_gltf_json(triangle_gltf().dump());
  ASSERT_TRUE(root) << root.error().message;
  std::string nested = "{\"asset\":{\"version\":\"2.0\"},\"extras\":" + std::string(60, '[') +
                       std::string(60, ']') + "}";
  EXPECT_TRUE(parse_gltf_json(nested));
  nested = "{\"extras\":" + std::string(64, '[') + std::string(64, ']') + "}";
  EXPECT_FALSE(parse_gltf_json(nested));
}

// Shallow but dense: a DOM of empty objects costs about 100 bytes each.
TEST(GltfJson, TooManyContainersAreRefused) {
  std::string dense = "{\"asset\":{\"version\":\"2.0\"},\"extras\":[";
  for (std::size_t i = 0; i < kMaxGltfJsonContainers; ++i) dense += "{},";
  dense += "{}]}";
  auto root = parse_gltf_json(dense);
  ASSERT_FALSE(root);
  EXPECT_NE(root.error().message.find("arrays and objects"), std::string::npos);
}

// nlohmann's parser callback would be quadratic here (each object's end searches its parent):
// 200,000 objects in one array parse in linear time (quadratic: minutes).
TEST(GltfJson, AnArrayOfManyObjectsParsesInLinearTime) {
  std::string many = "{\"asset\":{\"version\":\"2.0\"},\"extras\":[";
  for (int i = 0; i < 200'000; ++i) many += "{\"a\":1},";
  many += "{}]}";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(parse_gltf_json(many));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(GltfJson, AGlbOfAnotherVersionOrLayoutIsRefused) {
  std::string glb = glb_container(triangle_gltf().dump(), "");
  glb[4] = 1;  // version 1
  EXPECT_FALSE(split_glb(glb));
  EXPECT_FALSE(split_glb("glTF"));
}

}  // namespace
}  // namespace reebdex::testing
