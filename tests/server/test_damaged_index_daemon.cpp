// A daemon on an index with a damaged model, the real binary on a loopback port: the model is left
// out of every answer (searches rank the others, every distance a number), named at start in the
// log, counted by GET /v1/collections/{c} and /metrics, and whole again once written anew.
#include <gtest/gtest.h>
#include <httplib.h>

#include <nlohmann/json.hpp>
#include <string>

#include "support/command_run.h"
#include "support/daemon_process.h"
#include "support/http_testing.h"
#include "support/raw_sql.h"

namespace reebdex {
namespace {

using namespace testing;
using nlohmann::json;

const std::string kMeshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/";

TEST(DamagedIndexDaemon, ADamagedModelIsLeftOutCountedAndMendedByAWrite) {
  TempDir dir("reebdex-damaged");
  const std::string db = dir.file("idx.db");
  ASSERT_EQ(run_reebdex("index --db " + db + " --collection c " + kMeshes + "cat0.off " + kMeshes +
                        "cat1.off " + kMeshes + "dog0.off")
                .exit_code,
            0);
  // One value changed behind reebdex's back: its checksum no longer matches.
  sql_run(db,
          "UPDATE charts SET area_ratio = area_ratio * 0.9 WHERE chart_index = 0 AND "
          "model_id = (SELECT id FROM models WHERE external_id = 'cat1.off')");
  Daemon daemon({"--db", db, "--listen", "127.0.0.1:0"}, dir.file("daemon.log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  EXPECT_NE(daemon.log().find("collection c: 1 damaged models left out of ranking"),
            std::string::npos)
      << daemon.log();
  EXPECT_NE(daemon.log().find("cat1.off: its rows do not match their checksum"), std::string::npos)
      << daemon.log();
  httplib::Client client("127.0.0.1", daemon.port());

  auto collection = client.Get("/v1/collections/c");
  ASSERT_TRUE(collection && collection->status == 200);
  json info = json::parse(collection->body);
  EXPECT_EQ(info["damaged_models"], 1);
  ASSERT_EQ(info["damaged"].size(), 1u);
  EXPECT_EQ(info["damaged"][0]["id"], "cat1.off");
  auto metrics = client.Get("/metrics");
  ASSERT_TRUE(metrics && metrics->status == 200);
  EXPECT_NE(metrics->body.find("reebdex_damaged_models{collection=\"c\"} 1"), std::string::npos);

  // Its summary is served, with why it is left out, and none of its damaged charts (a review
  // found them served, and a damaged BLOB answered 500).
  auto model = client.Get("/v1/collections/c/models/cat1.off");
  ASSERT_TRUE(model && model->status == 200) << (model ? model->body : "");
  EXPECT_EQ(json::parse(model->body)["damaged"], "its rows do not match their checksum");
  EXPECT_FALSE(json::parse(model->body).contains("charts"));
  EXPECT_TRUE(
      json::parse(client.Get("/v1/collections/c/models/cat0.off")->body).contains("charts"));

  const std::string cat1 = read_file(kMeshes + "cat1.off");
  auto search =
      client.Post("/v1/collections/c/search?format=off&k=10", cat1, "application/octet-stream");
  ASSERT_TRUE(search && search->status == 200) << (search ? search->body : "");
  json results = json::parse(search->body)["results"];
  ASSERT_EQ(results.size(), 2u) << search->body;
  for (const json& r : results) {
    EXPECT_NE(r["id"], "cat1.off");
    EXPECT_TRUE(r["distance"].is_number()) << r.dump();
  }

  auto put =
      client.Put("/v1/collections/c/models/cat1.off?format=off", cat1, "application/octet-stream");
  ASSERT_TRUE(put);
  EXPECT_EQ(put->status, 200) << put->body;
  info = json::parse(client.Get("/v1/collections/c")->body);
  EXPECT_EQ(info["damaged_models"], 0);
  results = json::parse(
      client.Post("/v1/collections/c/search?format=off&k=1", cat1, "application/octet-stream")
          ->body)["results"];
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0]["id"], "cat1.off");
}

}  // namespace
}  // namespace reebdex
