// glTF uploads through the real daemon: a GLB is indexed (format named, or recognised from its
// bytes) and found again by a search; a .gltf whose buffer is a separate file is refused with
// its code and the uri unless it comes as another part; a glTF on which Assimp would allocate
// 4.8 GB stops at its child's limit and the daemon keeps serving.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/asset_files.h"
#include "support/http_api_fixture.h"

namespace reebdex::testing {
namespace {

using nlohmann::json;

std::string formats_file(const std::string& name) {
  std::string path = REEBDEX_SHARED_DIR;
  path += "/datasets/formats/";
  path += name;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class AssetUploads : public HttpApi {
 protected:
  void SetUp() override {
    if (formats_file("Duck.glb").empty()) GTEST_SKIP() << "the formats test set is not there";
  }
};

TEST_F(AssetUploads, AGlbIsIndexedAndFound) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "assets");
  auto duck = c->Post("/v1/collections/assets/models?id=duck&format=glb", bearer(kAdminKey),
                      formats_file("Duck.glb"), "application/octet-stream");
  ASSERT_TRUE(duck);
  ASSERT_EQ(duck->status, 201) << duck->body;
  EXPECT_EQ(body_json(duck)["format"], "glb");
  // No format named: recognised from the GLB magic.
  auto truck = c->Post("/v1/collections/assets/models?id=truck", bearer(kAdminKey),
                       formats_file("CesiumMilkTruck.glb"), "application/octet-stream");
  ASSERT_TRUE(truck);
  ASSERT_EQ(truck->status, 201) << truck->body;
  EXPECT_EQ(body_json(truck)["format"], "glb");

  auto search = c->Post("/v1/collections/assets/search?k=2", bearer(kSearchKey),
                        formats_file("Duck.glb"), "model/gltf-binary");
  ASSERT_TRUE(search);
  ASSERT_EQ(search->status, 200) << search->body;
  EXPECT_EQ(body_json(search)["results"][0]["id"], "duck");

  auto stored = c->Get("/v1/collections/assets/models/duck/mesh", bearer(kAdminKey));
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->status, 200);
  EXPECT_EQ(stored->get_header_value("X-Mesh-Format"), "glb");
  EXPECT_EQ(stored->body, formats_file("Duck.glb"));
}

TEST_F(AssetUploads, AGltfWithASeparateBufferIsRefusedWithTheUri) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "assets");
  auto r = c->Post("/v1/collections/assets/models?id=square&filename=Mesh_PrimitiveMode_04.gltf",
                   bearer(kAdminKey), formats_file("Mesh_PrimitiveMode_04.gltf"),
                   "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 422) << r->body;
  const json error = body_json(r)["error"];
  EXPECT_EQ(error["code"], "mesh_buffer_missing");
  EXPECT_NE(error["message"].get<std::string>().find("Mesh_PrimitiveMode_04.bin"),
            std::string::npos)
      << error.dump();
}

// The buffer as another part, named by its uri: embedded, so that the stored .gltf reads alone.
TEST_F(AssetUploads, AGltfWithItsBufferAsAnotherPartIsIndexed) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "assets");
  httplib::MultipartFormDataItems items = {
      {"mesh", formats_file("TestScene.gltf"), "TestScene.gltf", "model/gltf+json"},
      {"buffer", formats_file("TestScene.bin"), "TestScene.bin", "application/octet-stream"}};
  auto r = c->Post("/v1/collections/assets/models?id=scene", bearer(kAdminKey), items);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  auto stored = c->Get("/v1/collections/assets/models/scene/mesh", bearer(kAdminKey));
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->body.find("TestScene.bin"), std::string::npos);
  EXPECT_NE(stored->body.find("data:application/octet-stream;base64,"), std::string::npos);

  items[1].filename = "Other.bin";  // not the uri the .gltf names
  auto missing = c->Post("/v1/collections/assets/models?id=scene2", bearer(kAdminKey), items);
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 422) << missing->body;
  EXPECT_EQ(body_json(missing)["error"]["code"], "mesh_buffer_missing");
}

// A 530-byte glTF on which Assimp would allocate 4.8 GB: refused from its accessor's count before
// the reader, the daemon answers and goes on serving.
TEST_F(AssetUploads, AHostileGltfLeavesTheDaemonServing) {
  auto daemon = start();
  auto c = client(*daemon);
  auto r = c->Post("/v1/signatures?format=gltf", bearer(kAdminKey),
                   gltf_with_huge_sparse_accessor(), "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 422) << r->body;
  EXPECT_EQ(body_json(r)["error"]["code"], "mesh_expansion_limit");
  auto health = c->Get("/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  auto fine = c->Post("/v1/signatures", bearer(kAdminKey), formats_file("Duck.glb"),
                      "application/octet-stream");
  ASSERT_TRUE(fine);
  EXPECT_EQ(fine->status, 200) << fine->body;
}

}  // namespace
}  // namespace reebdex::testing
