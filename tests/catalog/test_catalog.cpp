// The use cases on a real SQLite index with real TOSCA meshes: a collection's settings go in at
// creation, come back after a reopen, and decide how its models and its queries are analysed and
// ranked; a write whose analysis a reindex overtook is analysed again with the new settings; the
// command line's open-or-create refuses settings other than the collection's.
#include <gtest/gtest.h>

#include "catalog/catalog.h"
#include "support/catalog_fixture.h"
#include "support/http_testing.h"

namespace reebdex {
namespace {

using testing::tosca_mesh;

class CatalogTest : public testing::CatalogFixture {
 protected:
  StoredModel put(const std::string& collection, const std::string& name) {
    const auto mesh = tosca_mesh(name);
    EXPECT_FALSE(mesh.empty()) << name;
    auto stored = catalog_->put_model(collection, {name, "", mesh, MeshFormat::off}, false);
    EXPECT_TRUE(stored) << stored.error().message;
    return stored ? std::move(*stored) : StoredModel{};
  }
  static ChartSet charts_with(const std::string& name, const CollectionSettings& settings) {
    auto a = analyse_mesh_bytes(tosca_mesh(name), MeshFormat::off, settings.analysis);
    EXPECT_TRUE(a) << a.error().message;
    return a ? chart_set(a->signature) : ChartSet{};
  }
};

TEST_F(CatalogTest, SettingsGoInAtCreationAndComeBackAfterAReopen) {
  auto created = catalog_->create_collection(
      "coarse", {{"persistence", "0.2"}, {"chart_metric", "l1"}, {"area_weight", "false"}});
  ASSERT_TRUE(created) << created.error().message;
  ASSERT_TRUE(catalog_->create_collection("plain", {}));
  open();
  auto coarse = catalog_->collection("coarse");
  ASSERT_TRUE(coarse) << coarse.error().message;
  EXPECT_EQ(setting_text(coarse->info.settings, "persistence"), "0.2");
  EXPECT_EQ(setting_text(coarse->info.settings, "chart_metric"), "l1");
  EXPECT_EQ(setting_text(coarse->info.settings, "area_weight"), "false");
  // Omitted keys took the defaults, and were written down.
  EXPECT_EQ(setting_text(coarse->info.settings, "feature_radius"), "0.1");
  auto plain = catalog_->collection("plain");
  ASSERT_TRUE(plain);
  EXPECT_EQ(setting_texts(plain->info.settings), setting_texts(CollectionSettings{}));
  // The published snapshot holds the same settings as the rows.
  EXPECT_EQ(setting_texts(index_->snapshot()->find("coarse")->settings),
            setting_texts(coarse->info.settings));
}

TEST_F(CatalogTest, ABadSettingCreatesNothing) {
  auto refused = catalog_->create_collection("c", {{"persistance", "0.1"}});
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, "invalid_setting");
  EXPECT_NE(refused.error().message.find("persistance"), std::string::npos);
  EXPECT_FALSE(catalog_->collection("c"));
  refused = catalog_->create_collection("c", {{"signature_version", "1"}});
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, "invalid_setting");
}

TEST_F(CatalogTest, ModelsAndQueriesAreAnalysedWithTheCollectionsSettings) {
  CollectionSettings coarse;
  ASSERT_FALSE(set_setting(coarse, "persistence", "0.25"));
  ASSERT_FALSE(set_setting(coarse, "chart_metric", "l1"));
  const ChartSet fine_charts = charts_with("dog0", CollectionSettings{});
  const ChartSet coarse_charts = charts_with("dog0", coarse);
  ASSERT_NE(fine_charts.size(), coarse_charts.size()) << "dog0 needs two chart counts here";

  ASSERT_TRUE(catalog_->create_collection("coarse", setting_texts(coarse)));
  ASSERT_TRUE(catalog_->create_collection("fine", {}));
  for (const char* name : {"cat0", "dog0", "horse0"}) {
    put("coarse", name);
    put("fine", name);
  }
  EXPECT_EQ(catalog_->model("coarse", "dog0")->charts.size(), coarse_charts.size());
  EXPECT_EQ(catalog_->model("fine", "dog0")->charts.size(), fine_charts.size());

  const std::string query = tosca_mesh("dog0");
  for (const auto& [collection, expected] :
       {std::pair{"coarse", coarse_charts}, std::pair{"fine", fine_charts}}) {
    auto answer = catalog_->search(collection, query, MeshFormat::off, 3);
    ASSERT_TRUE(answer) << answer.error().message;
    EXPECT_EQ(answer->query.size(), expected.size()) << collection;
    ASSERT_FALSE(answer->ranked.empty());
    // The same mesh analysed the same way: distance 0 to itself.
    EXPECT_EQ(answer->collection->models.id(answer->ranked[0].index), "dog0") << collection;
    EXPECT_EQ(answer->ranked[0].distance, 0.0) << collection;
    // The charts view shows the charts the index holds.
    auto view = catalog_->charts_view(collection, "dog0");
    ASSERT_TRUE(view) << view.error().message;
    EXPECT_EQ(view->analysis.signature.charts.size(), expected.size()) << collection;
  }
  // The coarse collection ranks with its own metric, plain L1 of lambda itself: its snapshot
  // keeps the samples as analysed (the log metric's collections keep their logarithms), and the
  // log metric on the same charts gives other distances.
  auto coarse_similar = catalog_->similar("coarse", "horse0", 2);
  ASSERT_TRUE(coarse_similar);
  const auto& c = *coarse_similar->collection;
  const std::size_t horse = std::size_t(coarse_similar->query);
  const std::size_t other = std::size_t(coarse_similar->ranked[0].index);
  // With the rigid weight ranking auto chose for the collection (catalog/term_weights.h).
  ModelDistanceOptions ranked_with = coarse.distance;
  ranked_with.rigid_weight = coarse_similar->weights->rigid_weight;
  EXPECT_EQ(coarse_similar->ranked[0].distance,
            model_distance(c.models.charts(horse), c.models.charts(other), ranked_with).distance);
  const auto stored = [&](std::size_t at, SampleScale scale) {
    return chart_set_from_stored(catalog_->model("coarse", c.models.id(at))->charts, {}, scale);
  };
  EXPECT_EQ(c.models.charts(horse).disks[0].samples,
            stored(horse, SampleScale::linear).disks[0].samples);
  ModelDistanceOptions log_metric = coarse.distance;
  log_metric.metric = ChartMetric::signature_log_l1;
  EXPECT_NE(
      coarse_similar->ranked[0].rcu,
      model_distance(stored(horse, SampleScale::log), stored(other, SampleScale::log), log_metric)
          .rcu);
}

TEST_F(CatalogTest, OpenOrCreateRefusesOtherSettingsThanTheCollectionsOwn) {
  ASSERT_TRUE(catalog_->open_or_create_collection("c", {{"persistence", "0.1"}}));
  EXPECT_TRUE(catalog_->open_or_create_collection("c", {}));
  EXPECT_TRUE(catalog_->open_or_create_collection("c", {{"persistence", "0.1"}}));
  auto refused = catalog_->open_or_create_collection("c", {{"persistence", "0.2"}});
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, "settings_differ");
  EXPECT_NE(refused.error().message.find("persistence = 0.1"), std::string::npos)
      << refused.error().message;
  EXPECT_NE(refused.error().message.find("reindex"), std::string::npos);
}

TEST_F(CatalogTest, AWriteOvertakenByAReindexIsAnalysedAgainWithTheNewSettings) {
  ASSERT_TRUE(catalog_->create_collection("c", {}));
  put("c", "dog0");
  CollectionSettings coarse;
  ASSERT_FALSE(set_setting(coarse, "persistence", "0.25"));
  // The first analysis of the write below lets a reindex to `coarse` land before it returns,
  // as a reindex finishing during a long upload would.
  int analyses = 0;
  ModelIndex* index = index_.get();
  open([&](std::string_view bytes, MeshFormat format, const AnalysisOptions& options, double* ms) {
    auto analysis = analyse_at_once(bytes, format, options, ms);
    if (analyses++ == 0) {
      auto before = index->snapshot()->find("c");
      auto mesh = index->mesh("c", "dog0");
      auto a = analyse_mesh_bytes(mesh->bytes, mesh->format, coarse.analysis);
      const RebuiltCollection rebuilt{
          {"dog0", rebuilt_charts("dog0", sha256_hex(mesh->bytes), *a)}};
      auto swapped = index->replace_charts("c", coarse, version_of(*before), rebuilt);
      EXPECT_TRUE(swapped && swapped->replaced);
    }
    return analysis;
  });
  index = index_.get();
  const StoredModel stored = put("c", "cat0");
  EXPECT_EQ(analyses, 2) << "analysed again after the settings changed";
  EXPECT_EQ(catalog_->model("c", "cat0")->charts.size(), charts_with("cat0", coarse).size());
  EXPECT_EQ(stored.analysis->signature.charts.size(), charts_with("cat0", coarse).size());
}

TEST_F(CatalogTest, AStaleWriteIsRefusedInsideItsTransaction) {
  ASSERT_TRUE(catalog_->create_collection("c", {}));
  const auto mesh = tosca_mesh("cat0");
  auto a = analyse_mesh_bytes(mesh, MeshFormat::off);
  ASSERT_TRUE(a);
  const CollectionVersion first = version_of(*index_->snapshot()->find("c"));
  ASSERT_TRUE(index_->replace_charts("c", CollectionSettings{}, first, {}));  // generation 1 -> 2
  auto refused = index_->put_model("c", {"cat0", "", mesh, MeshFormat::off, &*a}, false, first);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, "settings_changed");
  EXPECT_EQ(catalog_->models("c", 0, 10)->total, 0);
  EXPECT_TRUE(index_->snapshot()->find("c")->models.size() == 0);
}

}  // namespace
}  // namespace reebdex
