// Attacks on the readers as a client sends them to the real daemon: a GLB whose buffer
// names a key file on the server (its answer must not depend on the file's bytes: the file is
// never opened), a .gltf whose 200 buffers name one multipart part, a small GLB instancing one
// mesh 3,000 times, 1 MB of '[' as a .gltf. Each is refused with its code and the daemon serves.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/hostile_gltf.h"
#include "support/http_api_fixture.h"

namespace reebdex::testing {
namespace {

using nlohmann::json;

class ReaderAttacks : public HttpApi {};

TEST_F(ReaderAttacks, AGlbNamingAServerFileGetsAnAnswerThatDoesNotDependOnIt) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "assets");
  const std::string secret = dir.file("secret.key");
  const std::string relative =
      std::filesystem::relative(secret, std::filesystem::current_path()).string();
  for (const std::string& uri : {secret, "file://" + secret, relative}) {
    std::vector<std::string> answers;
    // The file's bytes twice different: a valid buffer (a read would succeed), then a key.
    for (const std::string& content :
         {triangle_buffer(), std::string("0123456789abcdef0123456789ab\n")}) {
      std::ofstream(secret, std::ios::binary) << content;
      auto r = c->Post("/v1/collections/assets/search?format=glb", bearer(kSearchKey),
                       glb_naming(uri), "model/gltf-binary");
      ASSERT_TRUE(r);
      EXPECT_EQ(r->status, 422) << r->body;
      EXPECT_EQ(body_json(r)["error"]["code"], "mesh_buffer_missing") << r->body;
      answers.push_back(r->body);
    }
    EXPECT_EQ(answers[0], answers[1]) << uri;
  }
  auto health = c->Get("/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
}

TEST_F(ReaderAttacks, ExpansionsAreRefusedBeforeTheyAllocate) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "assets");
  json root = triangle_gltf();
  root["buffers"] = json::array();
  for (int i = 0; i < 200; ++i)
    root["buffers"].push_back({{"byteLength", 36}, {"uri", "part.bin"}});
  httplib::MultipartFormDataItems items = {
      {"mesh", root.dump(), "scene.gltf", "model/gltf+json"},
      {"buffer", std::string(1 << 20, 'x'), "part.bin", "application/octet-stream"}};
  auto embedded = c->Post("/v1/collections/assets/models?id=many", bearer(kAdminKey), items);
  ASSERT_TRUE(embedded);
  EXPECT_EQ(embedded->status, 422) << embedded->body;
  EXPECT_EQ(body_json(embedded)["error"]["code"], "mesh_expansion_limit");

  auto instanced = c->Post("/v1/signatures?format=glb", bearer(kAdminKey),
                           glb_instancing(600, 3000), "model/gltf-binary");
  ASSERT_TRUE(instanced);
  EXPECT_EQ(instanced->status, 422) << instanced->body;
  EXPECT_EQ(body_json(instanced)["error"]["code"], "mesh_expansion_limit");

  auto deep = c->Post("/v1/signatures?format=gltf", bearer(kAdminKey), std::string(1'000'000, '['),
                      "model/gltf+json");
  ASSERT_TRUE(deep);
  EXPECT_EQ(deep->status, 400) << deep->body;
  EXPECT_EQ(body_json(deep)["error"]["code"], "mesh_parse_error");

  auto fine = c->Post("/v1/signatures?format=glb", bearer(kAdminKey), glb_instancing(600, 4),
                      "model/gltf-binary");
  ASSERT_TRUE(fine);
  EXPECT_EQ(fine->status, 200) << fine->body;
}

}  // namespace
}  // namespace reebdex::testing
