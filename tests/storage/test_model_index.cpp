// ModelIndex on real SQLite files with real analyses (generated shapes and TOSCA meshes):
// collections and models are created, listed, paged, replaced and deleted (cascading to their
// rows), the snapshot holds their chart sets, and awkward ids go through bound parameters. What
// survives a reopen is in test_model_index_persistence, what is refused in
// test_model_index_refusals, readers beside writers in test_model_index_concurrency. Row counts
// are checked with raw sqlite3 on the closed file.
#include <gtest/gtest.h>

#include <algorithm>
#include <ctime>
#include <regex>
#include <string>
#include <vector>

#include "core/pipeline/analysis_chart_set.h"
#include "storage/model_index.h"
#include "support/model_index_fixture.h"
#include "support/raw_sql.h"
#include "support/snapshot_equality.h"

namespace reebdex {
namespace {

using namespace testing;

// --- collections ---------------------------------------------------------------------------------

TEST_F(ModelIndexTest, CreatesListsAndDeletesCollections) {
  auto index = open_index();
  ASSERT_TRUE(index);
  ASSERT_TRUE(index->create_collection("zebra"));
  Result<CollectionInfo> made = index->create_collection("apes");
  ASSERT_TRUE(made) << made.error().message;
  EXPECT_EQ(made->name, "apes");
  EXPECT_EQ(made->models, 0);

  Result<std::vector<CollectionInfo>> all = index->collections();
  ASSERT_TRUE(all);
  ASSERT_EQ(all->size(), 2u);
  EXPECT_EQ((*all)[0].name, "apes");  // by name
  EXPECT_EQ((*all)[1].name, "zebra");
  EXPECT_EQ((*all)[0].created_at, made->created_at);

  EXPECT_EQ(index->create_collection("apes").error().code, "collection_exists");
  ASSERT_EQ(index->snapshot()->collections.size(), 2u);
  EXPECT_NE(index->snapshot()->find("zebra"), nullptr);

  ASSERT_TRUE(index->delete_collection("apes"));
  EXPECT_EQ(index->collection("apes").error().code, "collection_not_found");
  EXPECT_EQ(index->delete_collection("apes").error().code, "collection_not_found");
  EXPECT_EQ(index->snapshot()->find("apes"), nullptr);
  ASSERT_TRUE(index->collection("zebra"));
}

TEST_F(ModelIndexTest, CreatedAtIsUtcIso8601FromTheClock) {
  auto index = open_index();
  const std::time_t before = std::time(nullptr);
  Result<CollectionInfo> made = index->create_collection("c");
  const std::time_t after = std::time(nullptr);
  ASSERT_TRUE(made);
  ASSERT_TRUE(std::regex_match(made->created_at, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")))
      << made->created_at;
  std::tm utc{};
  ASSERT_NE(strptime(made->created_at.c_str(), "%Y-%m-%dT%H:%M:%SZ", &utc), nullptr);
  const std::time_t stamped = timegm(&utc);
  EXPECT_GE(stamped, before);
  EXPECT_LE(stamped, after);
  auto put = index->put_model("c", to_store(sample("sphere")), false);
  ASSERT_TRUE(put);
  EXPECT_GE(put->created_at, made->created_at);  // ISO 8601 sorts as text
}

TEST_F(ModelIndexTest, DeletingACollectionCascadesToItsModelsAndCharts) {
  {
    auto index = open_index();
    put_all(*index, "doomed");
    ASSERT_TRUE(index->create_collection("kept"));
    ASSERT_TRUE(index->put_model("kept", to_store(sample("cat0")), false));
  }
  const std::int64_t cat_charts = std::int64_t(sample("cat0").analysis.signature.charts.size());
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM models"), std::int64_t(samples().size()) + 1);
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM charts"), total_charts() + cat_charts);
  {
    auto index = open_index();
    ASSERT_TRUE(index->delete_collection("doomed"));
    EXPECT_EQ(index->snapshot()->collections.size(), 1u);
  }
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM collections"), 1);
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM models"), 1);
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM charts"), cat_charts);
}

// --- models --------------------------------------------------------------------------------------

TEST_F(ModelIndexTest, SummaryDescribesTheAnalysis) {
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("c"));
  const Sample& s = sample("genus2");
  Result<ModelSummary> put = index->put_model("c", to_store(s), false);
  ASSERT_TRUE(put) << put.error().message;
  EXPECT_EQ(put->id, "genus2");
  EXPECT_EQ(put->label, "holes");
  EXPECT_EQ(put->vertices, s.analysis.clean.mesh.vertex_count());
  EXPECT_EQ(put->faces, s.analysis.clean.mesh.triangle_count());
  EXPECT_EQ(put->genus, 2);
  EXPECT_EQ(put->charts, int(s.analysis.signature.charts.size()));
  EXPECT_DOUBLE_EQ(put->surface_area, s.analysis.signature.surface_area);
  EXPECT_EQ(put->content_hash, sha256_hex(s.bytes));
  EXPECT_EQ(put->signature_version, kSignatureVersion);
  Result<ModelSummary> read = index->model("c", "genus2");
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(read->id, put->id);
  EXPECT_EQ(read->vertices, put->vertices);
  EXPECT_EQ(read->faces, put->faces);
  EXPECT_EQ(read->genus, put->genus);
  EXPECT_EQ(read->charts, put->charts);
  EXPECT_EQ(read->surface_area, put->surface_area);
  EXPECT_EQ(read->content_hash, put->content_hash);
  EXPECT_EQ(read->created_at, put->created_at);
  EXPECT_EQ(index->collection("c")->models, 1);
}

TEST_F(ModelIndexTest, ListsModelsInIdOrderPaged) {
  auto index = open_index();
  put_all(*index, "c");
  std::vector<std::string> ids;
  for (const Sample& s : samples()) ids.push_back(s.id);
  std::sort(ids.begin(), ids.end());

  std::int64_t total = -1;
  Result<std::vector<ModelSummary>> all = index->models("c", 0, 100, &total);
  ASSERT_TRUE(all) << all.error().message;
  EXPECT_EQ(total, std::int64_t(ids.size()));
  ASSERT_EQ(all->size(), ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) EXPECT_EQ((*all)[i].id, ids[i]);
  EXPECT_EQ(index->snapshot()->find("c")->models.ids(), ids);  // the snapshot's order too

  std::vector<std::string> paged;
  for (std::int64_t offset = 0; offset < total; offset += 3) {
    Result<std::vector<ModelSummary>> page = index->models("c", offset, 3, &total);
    ASSERT_TRUE(page);
    EXPECT_LE(page->size(), 3u);
    for (const ModelSummary& m : *page) paged.push_back(m.id);
  }
  EXPECT_EQ(paged, ids);
  EXPECT_TRUE(index->models("c", total, 10, nullptr)->empty());
  EXPECT_TRUE(index->models("c", 0, 0, nullptr)->empty());
  EXPECT_TRUE(index->models("c", 0, -1, nullptr)->empty());  // never "no limit"
  EXPECT_EQ(index->models("c", -5, 2, nullptr)->front().id, ids[0]);
  EXPECT_EQ(index->models("missing", 0, 10, &total).error().code, "collection_not_found");
  const ModelSummary& cat =
      *std::find_if(all->begin(), all->end(), [](const ModelSummary& m) { return m.id == "cat0"; });
  EXPECT_EQ(cat.charts, int(sample("cat0").analysis.signature.charts.size()));
}

TEST_F(ModelIndexTest, DeletesModels) {
  auto index = open_index();
  put_all(*index, "c");
  ASSERT_TRUE(index->delete_model("c", "dog0"));
  EXPECT_EQ(index->model("c", "dog0").error().code, "model_not_found");
  EXPECT_EQ(index->delete_model("c", "dog0").error().code, "model_not_found");
  EXPECT_EQ(index->delete_model("nowhere", "dog0").error().code, "collection_not_found");
  const auto c = index->snapshot()->find("c");
  EXPECT_EQ(c->models.size(), samples().size() - 1);
  EXPECT_EQ(c->models.position_of("dog0"), std::nullopt);
  EXPECT_EQ(index->collection("c")->models, std::int64_t(samples().size()) - 1);
  index.reset();
  const std::int64_t dog_charts = std::int64_t(sample("dog0").analysis.signature.charts.size());
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM charts"), total_charts() - dog_charts);
}

TEST_F(ModelIndexTest, ExistingModelIsKeptUnlessReplaced) {
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("c"));
  Result<ModelSummary> first = index->put_model("c", to_store(sample("cat0"), "m", "first"), false);
  ASSERT_TRUE(first);
  const auto before = index->snapshot();

  Result<ModelSummary> again =
      index->put_model("c", to_store(sample("dog0"), "m", "second"), false);
  ASSERT_FALSE(again);
  EXPECT_EQ(again.error().code, "model_exists");
  EXPECT_EQ(index->snapshot(), before);  // nothing published
  EXPECT_EQ(index->model("c", "m")->label, "first");

  Result<ModelSummary> replaced =
      index->put_model("c", to_store(sample("dog0"), "m", "second"), true);
  ASSERT_TRUE(replaced) << replaced.error().message;
  EXPECT_EQ(replaced->label, "second");
  EXPECT_EQ(replaced->created_at, first->created_at);  // the model's, not the version's
  EXPECT_EQ(replaced->content_hash, sha256_hex(sample("dog0").bytes));
  const auto c = index->snapshot()->find("c");
  ASSERT_EQ(c->models.size(), 1u);
  EXPECT_EQ(c->models.label(0), "second");
  EXPECT_TRUE(same_set(c->models.charts(0), analysis_chart_set(sample("dog0").analysis)));
  EXPECT_EQ(index->mesh("c", "m")->bytes, sample("dog0").bytes);
  // The old version is still what `before` shows: readers holding it are unaffected.
  EXPECT_EQ(before->find("c")->models.label(0), "first");
  index.reset();
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM charts"),
            std::int64_t(sample("dog0").analysis.signature.charts.size()));  // no leftovers
}

TEST_F(ModelIndexTest, SnapshotHoldsTheChartSetsOfTheAnalyses) {
  auto index = open_index();
  put_all(*index, "c");
  const auto c = index->snapshot()->find("c");
  ASSERT_EQ(c->models.size(), samples().size());
  for (std::size_t i = 0; i < c->models.size(); ++i) {
    const Sample& s = sample(c->models.id(i));
    EXPECT_EQ(c->models.label(i), s.label);
    EXPECT_TRUE(same_set(c->models.charts(i), analysis_chart_set(s.analysis))) << s.id;
  }
}

// --- names ---------------------------------------------------------------------------------------

TEST_F(ModelIndexTest, AwkwardIdsAreJustText) {
  auto index = open_index();
  const std::string collection = "it's \"a\" collection; --";
  ASSERT_TRUE(index->create_collection(collection));
  const std::vector<std::string> ids = {"a\\b", "x'; DROP TABLE models; --", "日本語", "%_*?",
                                        "Robert'); DELETE FROM charts; --"};
  for (const std::string& id : ids) {
    Result<ModelSummary> put =
        index->put_model(collection, to_store(sample("sphere"), id, id), false);
    ASSERT_TRUE(put) << id << ": " << put.error().message;
  }
  for (const std::string& id : ids) {
    EXPECT_EQ(index->model(collection, id)->id, id);
    EXPECT_EQ(index->mesh(collection, id)->label, id);
  }
  EXPECT_EQ(index->collection(collection)->models, std::int64_t(ids.size()));
  // LIKE-style characters are not patterns: "%_*?" matches only itself.
  EXPECT_EQ(index->model(collection, "%").error().code, "model_not_found");
  ASSERT_TRUE(index->delete_model(collection, "a\\b"));
  index.reset();
  index = open_index();
  const auto c = index->snapshot()->find(collection);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->models.size(), ids.size() - 1);
  index.reset();
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM models"), std::int64_t(ids.size()) - 1);
  // collections, collection_settings, models, charts, spectra, model_checks, aliases,
  // thumbnails, payloads, rigid_terms, index_generation: nothing else was made.
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table'"), 11);
}

TEST_F(ModelIndexTest, InvalidNamesAreRefusedEverywhere) {
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("c"));
  const auto before = index->snapshot();
  const std::string long_name(129, 'n');
  for (const std::string& bad : {std::string(), long_name, std::string("a\nb"),
                                 std::string("\xff\xfe"), std::string("nul\0", 4)}) {
    EXPECT_EQ(index->create_collection(bad).error().code, "invalid_name");
    EXPECT_EQ(index->delete_collection(bad).error().code, "invalid_name");
    EXPECT_EQ(index->collection(bad).error().code, "invalid_name");
    EXPECT_EQ(index->put_model(bad, to_store(sample("sphere")), false).error().code,
              "invalid_name");
    EXPECT_EQ(index->put_model("c", to_store(sample("sphere"), bad, ""), false).error().code,
              "invalid_name");
    EXPECT_EQ(index->delete_model("c", bad).error().code, "invalid_name");
    EXPECT_EQ(index->model("c", bad).error().code, "invalid_name");
    EXPECT_EQ(index->mesh("c", bad).error().code, "invalid_name");
    EXPECT_EQ(index->content_hash("c", bad).error().code, "invalid_name");
    EXPECT_EQ(index->models(bad, 0, 10, nullptr).error().code, "invalid_name");
  }
  EXPECT_EQ(
      index->put_model("c", to_store(sample("sphere"), "ok", "bad\tlabel"), false).error().code,
      "invalid_name");
  EXPECT_TRUE(index->create_collection(std::string(128, 'n')));
  EXPECT_EQ(index->snapshot()->collections.size(), 2u);
  EXPECT_EQ(before->collections.size(), 1u);
}

TEST_F(ModelIndexTest, ModelWithoutAnAnalysisIsRefused) {
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("c"));
  Result<ModelSummary> put =
      index->put_model("c", {"m", "", "bytes", MeshFormat::off, nullptr}, false);
  ASSERT_FALSE(put);
  EXPECT_EQ(put.error().code, "storage_error");
}

}  // namespace
}  // namespace reebdex
