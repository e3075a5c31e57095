// A daemon on an index with a damaged model, the real binary on a loopback port: the model is left
// out of every answer (searches rank the others, every distance a number), named at start in the
// log, counted by GET /v1/collections/{c} and /metrics, and whole again once written anew. With
// such a model, a daemon killed after acknowledged writes starts again with them (its WAL is its
// own: the damage is the file's, not the WAL's). A model whose stored mesh is another's is named
// by GET .../mesh and .../charts and by a reindex, which fails rather than retrying forever.
#include <gtest/gtest.h>
#include <httplib.h>

#include <filesystem>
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

int index_three(const std::string& db) {
  return run_reebdex("index --db " + db + " --collection c " + kMeshes + "cat0.off " + kMeshes +
                     "cat1.off " + kMeshes + "dog0.off")
      .exit_code;
}

// One value of cat1.off changed behind reebdex's back: its checksum no longer matches.
void damage_cat1(const std::string& db) {
  sql_run(db,
          "UPDATE charts SET area_ratio = area_ratio * 0.9 WHERE chart_index = 0 AND "
          "model_id = (SELECT id FROM models WHERE external_id = 'cat1.off')");
}

TEST(DamagedIndexDaemon, ADamagedModelIsLeftOutCountedAndMendedByAWrite) {
  TempDir dir("reebdex-damaged");
  const std::string db = dir.file("idx.db");
  ASSERT_EQ(index_three(db), 0);
  damage_cat1(db);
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

// The review's start refused as a stale WAL, whose advice (move the WAL aside) lost three models.
TEST(DamagedIndexDaemon, ADamagedModelAndAKillKeepTheAcknowledgedWrites) {
  TempDir dir("reebdex-damaged");
  const std::string db = dir.file("idx.db");
  ASSERT_EQ(index_three(db), 0);
  damage_cat1(db);
  {
    Daemon daemon({"--db", db, "--listen", "127.0.0.1:0"}, dir.file("first.log"));
    ASSERT_GT(daemon.port(), 0) << daemon.log();
    httplib::Client client("127.0.0.1", daemon.port());
    for (const char* id : {"dog1", "horse0", "david0"}) {
      auto put = client.Put("/v1/collections/c/models/" + std::string(id) + "?format=off",
                            read_file(kMeshes + id + ".off"), "application/octet-stream");
      ASSERT_TRUE(put && put->status == 201) << id << ": " << (put ? put->body : "");
    }
    daemon.stop(SIGKILL);
  }
  ASSERT_GT(std::filesystem::file_size(db + "-wal"), 0u) << "the writes are in the WAL only";
  Daemon daemon({"--db", db, "--listen", "127.0.0.1:0"}, dir.file("second.log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  httplib::Client client("127.0.0.1", daemon.port());
  for (const char* id : {"dog1", "horse0", "david0"}) {
    auto got = client.Get("/v1/collections/c/models/" + std::string(id));
    EXPECT_TRUE(got && got->status == 200) << id << ": " << (got ? got->body : "");
  }
  const json info = json::parse(client.Get("/v1/collections/c")->body);
  EXPECT_EQ(info["damaged_models"], 1);
  EXPECT_EQ(info["models"], 6);
  EXPECT_NE(daemon.log().find("cat1.off: its rows do not match their checksum"), std::string::npos)
      << daemon.log();
}

// The review's GET of B's mesh answered C's bytes, and every reindex ended in reindex_contended.
TEST(DamagedIndexDaemon, AMeshThatIsAnothersIsNamedByEveryReadAndFailsAReindex) {
  TempDir dir("reebdex-damaged");
  const std::string db = dir.file("idx.db");
  ASSERT_EQ(index_three(db), 0);
  sql_run(db,
          "UPDATE models SET mesh = (SELECT mesh FROM models WHERE external_id = 'dog0.off'), "
          "mesh_size = (SELECT mesh_size FROM models WHERE external_id = 'dog0.off') "
          "WHERE external_id = 'cat1.off'");
  {
    Daemon daemon({"--db", db, "--listen", "127.0.0.1:0"}, dir.file("daemon.log"));
    ASSERT_GT(daemon.port(), 0) << daemon.log();
    httplib::Client client("127.0.0.1", daemon.port());
    for (const char* view : {"mesh", "charts"}) {
      auto got = client.Get("/v1/collections/c/models/cat1.off/" + std::string(view));
      ASSERT_TRUE(got);
      EXPECT_EQ(got->status, 500) << view << ": " << got->body;
      EXPECT_NE(got->body.find("model_damaged"), std::string::npos) << got->body;
      EXPECT_NE(got->body.find("model cat1.off of c"), std::string::npos) << got->body;
    }
    auto whole = client.Get("/v1/collections/c/models/dog0.off/mesh");
    ASSERT_TRUE(whole);
    EXPECT_EQ(whole->status, 200);
    EXPECT_EQ(whole->body, read_file(kMeshes + "dog0.off"));
  }
  const CommandRun reindex = run_reebdex_with_stderr("reindex --db " + db, 120);
  EXPECT_EQ(reindex.exit_code, 1) << reindex.err;
  EXPECT_NE(reindex.err.find("reindex_failed"), std::string::npos) << reindex.err;
  EXPECT_NE(reindex.err.find("cat1.off: model_damaged"), std::string::npos) << reindex.err;
}

}  // namespace
}  // namespace reebdex
