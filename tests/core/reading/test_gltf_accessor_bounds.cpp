// The bounds of every buffer, bufferView and accessor of a glTF are checked before Assimp reads
// it: a sparse accessor whose values lie past its buffer read the reader's memory,
// an accessor offset past its view read past it; each is refused with the member named.
#include <gtest/gtest.h>

#include "core/reading/gltf_accessor_bounds.h"
#include "core/reading/gltf_preflight.h"
#include "core/reading/mesh_reader.h"
#include "support/asset_files.h"
#include "support/hostile_gltf.h"

namespace reebdex::testing {
namespace {

using nlohmann::json;

// The code of the refusal of `root` as a .gltf, "" if it passes.
std::string refusal(const json& root) {
  auto error = check_gltf_before_reading(root.dump(), false);
  return error ? error->code : "";
}

TEST(GltfAccessorBounds, TheTrianglePasses) {
  EXPECT_EQ(refusal(triangle_gltf()), "");
  EXPECT_TRUE(read_mesh(triangle_gltf().dump(), MeshFormat::gltf));
}

TEST(GltfAccessorBounds, SparseValuesPastTheirBufferAreRefused) {
  json root = triangle_gltf();
  root["accessors"][0]["sparse"] = {{"count", 1},
                                    {"indices", {{"bufferView", 0}, {"componentType", 5121}}},
                                    {"values", {{"bufferView", 0}, {"byteOffset", 1 << 20}}}};
  auto soup = read_mesh(root.dump(), MeshFormat::gltf);
  ASSERT_FALSE(soup);
  EXPECT_EQ(soup.error().code, "mesh_parse_error");
  EXPECT_NE(soup.error().message.find("sparse.values"), std::string::npos) << soup.error().message;
}

TEST(GltfAccessorBounds, SparseIndicesPastTheAccessorAreRefused) {
  json root = triangle_gltf();
  // Bytes 12 to 15 of the buffer are 1.0f, 00 00 80 3f: byte 14 is 128, past the 3 positions.
  root["accessors"][0]["sparse"] = {
      {"count", 1},
      {"indices", {{"bufferView", 0}, {"byteOffset", 14}, {"componentType", 5121}}},
      {"values", {{"bufferView", 0}}}};
  EXPECT_EQ(refusal(root), "mesh_index_out_of_range");
  // Byte 12 is 0, a valid index as declared; but Assimp reads the index size from the sparse
  // object (unsigned short by default), here 4 bytes: 0x3f800000. Checked as Assimp reads it.
  root["accessors"][0]["sparse"]["indices"]["byteOffset"] = 12;
  EXPECT_EQ(refusal(root), "");
  root["accessors"][0]["sparse"]["componentType"] = 5125;
  EXPECT_EQ(refusal(root), "mesh_index_out_of_range");
}

TEST(GltfAccessorBounds, AccessorsAndViewsPastTheirBoundsAreRefused) {
  auto with = [](auto change) {
    json root = triangle_gltf();
    change(root);
    return refusal(root);
  };
  // Assimp 5.2 checks 4 + 4 * 3 <= 36 and reads bytes 4 to 40.
  EXPECT_EQ(with([](json& r) { r["accessors"][0]["byteOffset"] = 4; }), "mesh_parse_error");
  EXPECT_EQ(with([](json& r) { r["accessors"][0]["count"] = 4; }), "mesh_parse_error");
  EXPECT_EQ(with([](json& r) { r["bufferViews"][0]["byteLength"] = 40; }), "mesh_parse_error");
  EXPECT_EQ(with([](json& r) { r["bufferViews"][0]["byteOffset"] = -1; }), "mesh_parse_error");
  EXPECT_EQ(with([](json& r) { r["bufferViews"][0]["byteStride"] = 4; }), "mesh_parse_error");
  EXPECT_EQ(with([](json& r) { r["buffers"][0]["byteLength"] = 40; }), "mesh_parse_error");
  EXPECT_EQ(with([](json& r) { r["accessors"][0]["componentType"] = 9999; }), "mesh_parse_error");
  EXPECT_EQ(with([](json& r) { r["accessors"][0]["type"] = "VEC5"; }), "mesh_parse_error");
  EXPECT_EQ(with([](json& r) { r["accessors"][0]["count"] = 1.5; }), "mesh_parse_error");
  EXPECT_EQ(with([](json& r) { r["accessors"][0]["bufferView"] = 7; }), "mesh_parse_error");
  EXPECT_EQ(
      with([](json& r) {
        r["meshes"][0]["primitives"][0]["extensions"] = {
            {"KHR_draco_mesh_compression", {{"bufferView", 3}, {"attributes", json::object()}}}};
      }),
      "mesh_parse_error");
}

TEST(GltfAccessorBounds, ZerosWithoutABufferViewAreBoundedByTheFileSize) {
  json root = triangle_gltf();
  root["accessors"].push_back({{"componentType", 5126}, {"count", 100'000'000}, {"type", "VEC3"}});
  EXPECT_EQ(refusal(root), "mesh_expansion_limit");
  root["accessors"][1]["count"] = 1000;  // 12 kB: under the floor
  EXPECT_EQ(refusal(root), "");
}

TEST(GltfAccessorBounds, AGlbBufferIsItsBinChunk) {
  json root = triangle_gltf();
  root["buffers"][0].erase("uri");
  EXPECT_FALSE(check_gltf_before_reading(glb_container(root.dump(), triangle_buffer()), true));
  // The BIN chunk shorter than the buffer it holds.
  auto short_bin = check_gltf_before_reading(glb_container(root.dump(), std::string(8, 0)), true);
  ASSERT_TRUE(short_bin);
  EXPECT_EQ(short_bin->code, "mesh_parse_error");
  // A BIN chunk that says it is longer than the file.
  std::string glb = glb_container(root.dump(), triangle_buffer());
  glb.resize(glb.size() - 8);
  auto cut = check_gltf_before_reading(glb, true);
  ASSERT_TRUE(cut);
  EXPECT_EQ(cut->code, "mesh_parse_error");
}

}  // namespace
}  // namespace reebdex::testing
