// Reindexing a collection on a real index with real TOSCA meshes: searches running meanwhile
// never fail and never mix old charts with new settings (a stored mesh searched for is always at
// distance 0 of itself); models written during the reindex end up with the new settings' charts;
// a model the new settings refuse leaves the collection as it was; one reindex at a time, whose
// collection is placed beside the index as a load's; and the new settings and charts survive a
// reopen.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "catalog/catalog.h"
#include "core/pipeline/analysis_chart_set.h"
#include "support/catalog_fixture.h"
#include "support/http_testing.h"

namespace reebdex {
namespace {

using testing::tosca_mesh;

const std::vector<std::string> kModels = {"cat0",   "cat1",  "dog0",     "dog1",   "horse0",
                                          "horse5", "wolf0", "centaur0", "david0", "michael0"};

class ReindexTest : public testing::CatalogFixture {
 protected:
  void SetUp() override {
    CatalogFixture::SetUp();
    ASSERT_TRUE(catalog_->create_collection("c", {}));
    for (const std::string& name : kModels) put(name);
  }
  void put(const std::string& name) {
    auto stored = catalog_->put_model("c", {name, "", tosca_mesh(name), MeshFormat::off}, true);
    ASSERT_TRUE(stored) << name << ": " << stored.error().message;
  }
  // Every stored model's charts are those its mesh gives under the collection's settings.
  void expect_charts_of_the_settings() {
    const auto c = index_->snapshot()->find("c");
    ASSERT_TRUE(c);
    for (std::size_t i = 0; i < c->models.size(); ++i) {
      auto a =
          analyse_mesh_bytes(tosca_mesh(c->models.id(i)), MeshFormat::off, c->settings.analysis);
      ASSERT_TRUE(a);
      const ChartSet expected = analysis_chart_set(*a, sample_scale(c->settings.distance.metric));
      EXPECT_EQ(c->models.charts(i).size(), expected.size()) << c->models.id(i);
      // The spectrum and the rigid terms are rewritten with the charts.
      EXPECT_EQ(c->models.charts(i).log_spectrum, expected.log_spectrum) << c->models.id(i);
      EXPECT_EQ(c->models.charts(i).rigid, expected.rigid) << c->models.id(i);
      EXPECT_EQ(c->models.charts(i).d2, expected.d2) << c->models.id(i);
      EXPECT_EQ(model_distance(c->models.charts(i), expected, c->settings.distance).distance, 0.0)
          << c->models.id(i);
    }
  }
};

TEST_F(ReindexTest, SearchesDuringAReindexNeverFailNorMixSettings) {
  std::atomic<bool> reindexing{true};
  std::atomic<int> searches{0}, old_answers{0}, new_answers{0};
  std::vector<std::string> problems;
  std::mutex problems_mutex;
  auto searcher = [&](const std::string& name) {
    const std::string bytes = tosca_mesh(name);
    // Until two searches have begun after the reindex returned.
    for (int after = 0; after < 2;) {
      if (!reindexing.load()) ++after;
      auto answer = catalog_->search("c", bytes, MeshFormat::off, 3);
      std::lock_guard<std::mutex> lock(problems_mutex);
      ++searches;
      if (!answer) {
        problems.push_back(answer.error().code + ": " + answer.error().message);
        continue;
      }
      const auto& c = *answer->collection;
      // Query and collection analysed alike: the mesh finds itself at distance exactly 0.
      if (answer->ranked.empty() || c.models.id(answer->ranked[0].index) != name ||
          answer->ranked[0].distance != 0.0)
        problems.push_back("a mixed answer for " + name);
      (c.settings.analysis.signature.persistence_fraction == 0.07 ? old_answers : new_answers)++;
    }
  };
  std::thread a(searcher, "dog0"), b(searcher, "horse5");
  auto report = catalog_->reindex("c", {{"persistence", "0.2"}, {"feature_radius", "0.15"}});
  reindexing = false;
  a.join();
  b.join();
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_TRUE(problems.empty()) << problems.size() << " problems, the first: " << problems[0];
  EXPECT_GT(old_answers.load(), 0) << "no search ran during the reindex";
  EXPECT_GT(new_answers.load(), 0) << "no search ran after it";
  EXPECT_EQ(report->models, kModels.size());
  EXPECT_EQ(report->changed_settings, (std::vector<std::string>{"persistence", "feature_radius"}));
  EXPECT_EQ(setting_text(report->info.settings, "persistence"), "0.2");
  EXPECT_EQ(report->info.settings_generation, 2);
  expect_charts_of_the_settings();

  open();
  auto after = catalog_->collection("c");
  ASSERT_TRUE(after);
  EXPECT_EQ(setting_text(after->info.settings, "persistence"), "0.2");
  EXPECT_EQ(setting_text(after->info.settings, "feature_radius"), "0.15");
  expect_charts_of_the_settings();
}

TEST_F(ReindexTest, ModelsWrittenDuringAReindexGetTheNewSettingsCharts) {
  std::atomic<bool> reindexing{true};
  std::atomic<int> writes{0};
  std::thread writer([&] {
    // Replaced (new bytes under an old id), added and deleted while the reindex runs.
    const std::vector<std::pair<std::string, std::string>> swaps = {
        {"cat0", "cat2"}, {"dog1", "dog2"}, {"horse0", "horse6"}};
    for (std::size_t i = 0; reindexing.load() || i < 2; ++i) {
      const auto& [id, source] = swaps[i % swaps.size()];
      auto put = catalog_->put_model(
          "c", {id, "", tosca_mesh(i % 2 ? id : source), MeshFormat::off}, true);
      EXPECT_TRUE(put) << put.error().message;
      auto added = catalog_->put_model(
          "c", {"extra" + std::to_string(i), "", tosca_mesh("wolf1"), MeshFormat::off}, true);
      EXPECT_TRUE(added) << added.error().message;
      if (i > 0) {
        EXPECT_TRUE(catalog_->delete_model("c", "extra" + std::to_string(i - 1)));
      }
      ++writes;
    }
  });
  auto report = catalog_->reindex("c", {{"persistence", "0.2"}});
  reindexing = false;
  writer.join();
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_GT(writes.load(), 0);
  // Every model, including those written meanwhile, has the charts of persistence 0.2; the
  // ones written after the swap were analysed with it in the first place. (The extra models'
  // bytes are wolf1's: expect_charts_of_the_settings reads them by id, so check them apart.)
  const auto c = index_->snapshot()->find("c");
  auto wolf = analyse_mesh_bytes(tosca_mesh("wolf1"), MeshFormat::off, c->settings.analysis);
  ASSERT_TRUE(wolf);
  for (std::size_t i = 0; i < c->models.size(); ++i) {
    if (c->models.id(i).rfind("extra", 0) != 0) continue;
    EXPECT_EQ(model_distance(c->models.charts(i), chart_set(wolf->signature)).distance, 0.0);
  }
  for (const std::string id : {"cat0", "dog1", "horse0"}) {
    auto stored = catalog_->mesh("c", id);
    ASSERT_TRUE(stored);
    auto a = analyse_mesh_bytes(stored->bytes, stored->format, c->settings.analysis);
    ASSERT_TRUE(a);
    EXPECT_EQ(model_distance(chart_set_from_stored(catalog_->model("c", id)->charts),
                             chart_set(a->signature))
                  .distance,
              0.0)
        << id;
  }
}

TEST_F(ReindexTest, AModelTheNewSettingsRefuseLeavesTheCollectionAsItWas) {
  const auto before = index_->snapshot()->find("c");
  auto refused = catalog_->reindex("c", {{"max_vertices", "1000"}});
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, "reindex_failed");
  EXPECT_NE(refused.error().message.find("mesh_too_many_vertices"), std::string::npos)
      << refused.error().message;
  EXPECT_NE(refused.error().message.find("unchanged"), std::string::npos);
  const auto after = index_->snapshot()->find("c");
  EXPECT_EQ(after, before) << "a new snapshot was published";
  auto info = catalog_->collection("c");
  EXPECT_EQ(setting_text(info->info.settings, "max_vertices"), "2000000");
  EXPECT_EQ(info->info.settings_generation, 1);
  auto bad = catalog_->reindex("c", {{"persistence", "zero"}});
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, "invalid_setting");
}

TEST_F(ReindexTest, OneReindexOfACollectionAtATime) {
  std::optional<Error> second;
  auto report = catalog_->reindex("c", {}, [&](std::size_t done, std::size_t) {
    if (done == 1) {
      auto nested = catalog_->reindex("c", {});
      if (!nested) second = nested.error();
    }
  });
  ASSERT_TRUE(report) << report.error().message;
  ASSERT_TRUE(second) << "a second reindex ran beside the first";
  EXPECT_EQ(second->code, "reindex_running");
  // With the same settings the charts are the same, and the generation still moves on.
  EXPECT_TRUE(report->changed_settings.empty());
  EXPECT_EQ(report->info.settings_generation, 2);
  expect_charts_of_the_settings();
  // The collection made afresh is placed beside the index as a load places it, not on the heap.
  const auto c = index_->snapshot()->find("c");
  ASSERT_TRUE(c);
  for (const auto& page : c->models.pages()) {
    ASSERT_NE(page->arena, nullptr);
    for (const ChartSet& s : page->charts)
      EXPECT_EQ(s.rigid.get_allocator().resource(), page->arena.get());
  }
  EXPECT_TRUE(catalog_->reindex("c", {})) << "the claim was released";
}

}  // namespace
}  // namespace reebdex
