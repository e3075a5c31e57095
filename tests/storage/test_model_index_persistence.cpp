// What a ModelIndex file keeps (real SQLite files, real analyses): everything survives a reopen
// with identical signatures, stored meshes come back byte for byte, a damaged one is corrupt,
// write_copy gives a consistent copy, a write that returned survives a process that dies, and a
// loaded collection ranks exactly like the freshly computed charts.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/matching/ranking.h"
#include "core/pipeline/analysis_chart_set.h"
#include "storage/model_index.h"
#include "support/model_index_fixture.h"
#include "support/raw_sql.h"
#include "support/snapshot_equality.h"

namespace reebdex {
namespace {

using namespace testing;
namespace fs = std::filesystem;

// --- reopening, meshes, copies -------------------------------------------------------------------

TEST_F(ModelIndexTest, ReopeningFindsEverythingAsItWas) {
  std::shared_ptr<const IndexSnapshot> before;
  std::vector<ModelSummary> summaries;
  {
    auto index = open_index();
    put_all(*index, "first");
    ASSERT_TRUE(index->create_collection("second"));
    ASSERT_TRUE(index->create_collection("empty"));
    for (const char* id : {"horse0", "limbs3"})
      ASSERT_TRUE(index->put_model("second", to_store(sample(id), id, "other"), false));
    before = index->snapshot();
    summaries = *index->models("first", 0, 1000, nullptr);
  }
  auto index = open_index();
  ASSERT_TRUE(index);
  // Spectra included: a default collection keeps 20 eigenvalues of each model.
  ASSERT_GT(before->find("first")->models.size(), 0u);
  EXPECT_EQ(before->find("first")->models.charts(0).log_spectrum.size(), 20u);
  expect_same_snapshot(*before, *index->snapshot());
  EXPECT_EQ(index->snapshot()->collections.size(), 3u);
  EXPECT_TRUE(index->snapshot()->find("empty")->models.size() == 0);
  Result<std::vector<ModelSummary>> after = index->models("first", 0, 1000, nullptr);
  ASSERT_TRUE(after);
  ASSERT_EQ(after->size(), summaries.size());
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    EXPECT_EQ((*after)[i].id, summaries[i].id);
    EXPECT_EQ((*after)[i].content_hash, summaries[i].content_hash);
    EXPECT_EQ((*after)[i].created_at, summaries[i].created_at);
    EXPECT_EQ((*after)[i].charts, summaries[i].charts);
  }
}

TEST_F(ModelIndexTest, StoredMeshComesBackByteIdentical) {
  auto index = open_index();
  put_all(*index, "c");
  ASSERT_TRUE(index->put_model(
      "c", {"empty-bytes", "", "", MeshFormat::stl, &sample("sphere").analysis}, false));
  index.reset();
  index = open_index();  // from the file, not from memory
  for (const Sample& s : samples()) {
    Result<StoredMesh> mesh = index->mesh("c", s.id);
    ASSERT_TRUE(mesh) << s.id << ": " << mesh.error().message;
    EXPECT_EQ(mesh->bytes, s.bytes) << s.id;
    EXPECT_EQ(mesh->format, MeshFormat::off);
    EXPECT_EQ(mesh->label, s.label);
    Result<std::optional<std::string>> hash = index->content_hash("c", s.id);
    ASSERT_TRUE(hash);
    ASSERT_TRUE(hash->has_value());
    EXPECT_EQ(**hash, sha256_hex(s.bytes));
  }
  Result<StoredMesh> empty = index->mesh("c", "empty-bytes");
  ASSERT_TRUE(empty) << empty.error().message;
  EXPECT_EQ(empty->bytes, "");
  EXPECT_EQ(empty->format, MeshFormat::stl);
  EXPECT_FALSE(index->content_hash("c", "no-such-model")->has_value());
  EXPECT_EQ(index->content_hash("no-such", "x").error().code, "collection_not_found");
  EXPECT_EQ(index->mesh("c", "no-such-model").error().code, "model_not_found");
  index.reset();
  // Compressed: the file is smaller than the meshes it holds.
  std::int64_t bytes = 0;
  for (const Sample& s : samples()) bytes += std::int64_t(s.bytes.size());
  EXPECT_LT(sql_number(path_, "SELECT SUM(length(mesh)) FROM models"), bytes / 2);
  EXPECT_EQ(sql_number(path_, "SELECT SUM(mesh_size) FROM models"), bytes);
}

TEST_F(ModelIndexTest, DamagedStoredMeshIsCorrupt) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
    ASSERT_TRUE(index->put_model("c", to_store(sample("sphere")), false));
  }
  sql_run(path_, "UPDATE models SET mesh_size = mesh_size + 1");
  auto index = open_index();
  // The model's damage, named (docs/storage.md, Stored meshes), not the whole file's.
  auto mesh = index->mesh("c", "sphere");
  ASSERT_FALSE(mesh);
  EXPECT_EQ(mesh.error().code, "model_damaged");
  EXPECT_NE(mesh.error().message.find("model sphere of c: its stored mesh cannot be read"),
            std::string::npos)
      << mesh.error().message;
}

// A spectrum BLOB cut short (mid-value, or by a whole value), holding a value that no spectrum
// has, or missing leaves its model out of ranking, reported as damaged, when the index opens:
// ranking by it would be silently wrong.
TEST_F(ModelIndexTest, DamagedSpectrumLeavesItsModelOut) {
  for (const char* damage :
       {"UPDATE spectra SET eigenvalues = substr(eigenvalues, 1, 12)",
        "UPDATE spectra SET eigenvalues = zeroblob(160)",
        "UPDATE spectra SET eigenvalues = substr(eigenvalues, 1, 152)", "DELETE FROM spectra"}) {
    remove_files(path_);
    {
      auto index = open_index();
      ASSERT_TRUE(index->create_collection("c"));
      ASSERT_TRUE(index->put_model("c", to_store(sample("sphere")), false));
      ASSERT_TRUE(index->put_model("c", to_store(sample("cat0")), false));
    }
    ASSERT_EQ(sql_number(path_, "SELECT length(eigenvalues) FROM spectra LIMIT 1"), 160) << damage;
    sql_run(path_, std::string(damage) +
                       " WHERE model_id = (SELECT id FROM models WHERE external_id = 'sphere')");
    auto index = open_index();
    ASSERT_TRUE(index) << damage;
    const auto c = index->snapshot()->find("c");
    EXPECT_EQ(c->models.ids(), std::vector<std::string>{"cat0"}) << damage;
    ASSERT_EQ(c->damaged.size(), 1u) << damage;
    EXPECT_EQ(c->damaged[0].id, "sphere");
    const std::string& reason = c->damaged[0].reason;
    EXPECT_TRUE(reason.find("spectrum") != std::string::npos ||
                reason.find("checksum") != std::string::npos ||
                reason.find("eigenvalues where the collection keeps") != std::string::npos)
        << reason;
  }
}

// Deleting a model deletes its spectrum with it (ON DELETE CASCADE), and replacing it rewrites
// it: no row outlives its model or doubles.
TEST_F(ModelIndexTest, SpectrumRowsFollowTheirModels) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
    ASSERT_TRUE(index->put_model("c", to_store(sample("sphere")), false));
    ASSERT_TRUE(index->put_model("c", to_store(sample("sphere")), true));
    ASSERT_TRUE(index->put_model("c", to_store(sample("horse0")), false));
    ASSERT_TRUE(index->delete_model("c", "horse0"));
  }
  EXPECT_EQ(sql_number(path_, "SELECT count(*) FROM spectra"), 1);
  EXPECT_EQ(sql_number(path_,
                       "SELECT count(*) FROM spectra s JOIN models m ON m.id = s.model_id "
                       "WHERE m.external_id = 'sphere'"),
            1);
}

TEST_F(ModelIndexTest, WriteCopyIsAConsistentIndexAndNeverOverwrites) {
  auto index = open_index();
  put_all(*index, "c");
  const std::string copy = file_for("copy");
  Result<bool> written = index->write_copy(copy);
  ASSERT_TRUE(written) << written.error().message;
  ASSERT_TRUE(index->delete_model("c", "cat0"));  // later writes do not reach the copy
  Result<bool> again = index->write_copy(copy);
  ASSERT_FALSE(again);
  EXPECT_EQ(again.error().code, "storage_error");
  EXPECT_NE(again.error().message.find("already exists"), std::string::npos);
  auto copied = open_index(copy);
  ASSERT_TRUE(copied);
  const auto c = copied->snapshot()->find("c");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->models.size(), samples().size());
  EXPECT_EQ(copied->mesh("c", "cat0")->bytes, sample("cat0").bytes);
}

// A write that returned is on disk: a process that dies right after it (no destructors, no
// checkpoint; the WAL is left behind) loses nothing.
TEST_F(ModelIndexTest, CommittedWritesSurviveAProcessThatDies) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto index = ModelIndex::open(path_);
    bool ok = index && (*index)->create_collection("c") &&
              (*index)->put_model("c", to_store(sample("cat0")), false);
    _exit(ok ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  EXPECT_TRUE(fs::exists(path_ + "-wal"));
  auto index = open_index();
  ASSERT_TRUE(index);
  const auto c = index->snapshot()->find("c");
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->models.size(), 1u);
  EXPECT_TRUE(same_set(c->models.charts(0), analysis_chart_set(sample("cat0").analysis)));
  EXPECT_EQ(index->mesh("c", "cat0")->bytes, sample("cat0").bytes);
}

// --- ranking -------------------------------------------------------------------------------------

TEST_F(ModelIndexTest, LoadedCollectionRanksLikeTheFreshCharts) {
  {
    auto index = open_index();
    put_all(*index, "c");
  }
  auto index = open_index();
  const auto c = index->snapshot()->find("c");
  ASSERT_EQ(c->models.size(), samples().size());
  std::vector<ChartSet> fresh;
  for (const std::string& id : c->models.ids())
    fresh.push_back(analysis_chart_set(sample(id).analysis));
  const int k = int(fresh.size());
  for (const Sample& query : samples()) {
    const ChartSet q = analysis_chart_set(query.analysis);
    const std::vector<RankedModel> loaded = rank_models(q, c->models.chart_sets(), k);
    const std::vector<RankedModel> expected = rank_models(q, fresh, k);
    ASSERT_EQ(loaded.size(), expected.size());
    for (std::size_t r = 0; r < loaded.size(); ++r) {
      EXPECT_EQ(loaded[r].index, expected[r].index) << query.id << " rank " << r;
      EXPECT_EQ(loaded[r].distance, expected[r].distance) << query.id << " rank " << r;
      EXPECT_EQ(loaded[r].matches.size(), expected[r].matches.size());
    }
    EXPECT_EQ(c->models.id(std::size_t(loaded[0].index)), query.id);  // itself first, at distance 0
    EXPECT_EQ(loaded[0].distance, 0.0);
  }
}

}  // namespace
}  // namespace reebdex
