// A collection deleted and made again under its name is another collection (its uid, never
// reused): a model write, a reindex (PATCH of the settings) or an import task prepared against
// the old one is refused with "collection_replaced" and writes nothing into the new one, and a
// search ranks against the collection its query was analysed for. Each race
// is made deterministic by an analyser that deletes and re-creates the collection while the
// mesh is being analysed, inside the window between the preparation and the write.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "catalog/catalog.h"
#include "catalog/import_tasks.h"
#include "support/catalog_fixture.h"
#include "support/http_testing.h"

namespace reebdex {
namespace {

using testing::tosca_mesh;

class CollectionIdentity : public testing::CatalogFixture {
 protected:
  void SetUp() override {
    CatalogFixture::SetUp();
    ASSERT_TRUE(catalog_->create_collection("c", {}));
    ASSERT_TRUE(catalog_->put_model("c", {"dog0", "", tosca_mesh("dog0"), MeshFormat::off}, false));
    old_uid_ = index_->snapshot()->find("c")->uid;
  }
  // From now on, the first analysis deletes "c" and makes it again before it returns.
  void replace_during_the_first_analysis() {
    // index_ is read at the call: open() makes a new index.
    open([this](std::string_view bytes, MeshFormat format, const AnalysisOptions& options,
                double* ms) {
      if (!replaced_.exchange(true)) {
        EXPECT_TRUE(index_->delete_collection("c"));
        EXPECT_TRUE(index_->create_collection("c"));
      }
      return analyse_at_once(bytes, format, options, ms);
    });
  }
  // The new "c": another uid, no model, its own settings at generation 1.
  void expect_the_new_collection_untouched() {
    const auto now = index_->snapshot()->find("c");
    ASSERT_TRUE(now);
    EXPECT_TRUE(replaced_);
    EXPECT_NE(now->uid, old_uid_);
    EXPECT_EQ(now->models.size(), 0u);
    EXPECT_EQ(catalog_->models("c", 0, 10)->total, 0);
    EXPECT_EQ(now->settings_generation, 1);
    EXPECT_EQ(now->settings.analysis.signature.persistence_fraction,
              CollectionSettings{}.analysis.signature.persistence_fraction);
  }

  std::string old_uid_;
  std::atomic<bool> replaced_{false};
};

TEST_F(CollectionIdentity, UidsAreNeverReusedAndSurviveAReopen) {
  const std::string first = old_uid_;
  EXPECT_EQ(first.size(), 32u);
  ASSERT_TRUE(catalog_->delete_collection("c"));
  ASSERT_TRUE(catalog_->create_collection("c", {}));
  const std::string second = index_->snapshot()->find("c")->uid;
  EXPECT_NE(second, first);
  EXPECT_EQ(catalog_->collection("c")->info.uid, second);
  open();
  EXPECT_EQ(index_->snapshot()->find("c")->uid, second);
  EXPECT_EQ(catalog_->collections()->at(0).uid, second);
}

TEST_F(CollectionIdentity, AWritePreparedForTheDeletedCollectionIsRefused) {
  replace_during_the_first_analysis();
  auto put = catalog_->put_model("c", {"cat0", "", tosca_mesh("cat0"), MeshFormat::off}, true);
  ASSERT_FALSE(put);
  EXPECT_EQ(put.error().code, "collection_replaced") << put.error().message;
  expect_the_new_collection_untouched();
}

TEST_F(CollectionIdentity, AReindexOfTheDeletedCollectionLeavesTheNewOnesSettings) {
  replace_during_the_first_analysis();
  auto report = catalog_->reindex("c", {{"persistence", "0.25"}});
  ASSERT_FALSE(report);
  EXPECT_EQ(report.error().code, "collection_replaced") << report.error().message;
  expect_the_new_collection_untouched();
  EXPECT_EQ(catalog_->collection("c")->info.settings.analysis.signature.persistence_fraction,
            CollectionSettings{}.analysis.signature.persistence_fraction);
}

TEST_F(CollectionIdentity, AnImportTaskStopsWritingOnceItsCollectionIsReplaced) {
  replace_during_the_first_analysis();
  std::vector<ModelUpload> meshes;
  for (const char* name : {"cat0", "cat1", "horse0"})
    meshes.push_back({name, "", tosca_mesh(name), MeshFormat::off});
  ImportTasks tasks(*catalog_, 1);
  auto started = tasks.start("c", std::move(meshes));
  ASSERT_TRUE(started) << started.error().message;
  Result<TaskReport> report = started;
  for (int i = 0; i < 600 && report && report->state == TaskState::running; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    report = tasks.report(started->id);
  }
  ASSERT_TRUE(report);
  EXPECT_EQ(report->state, TaskState::done);
  EXPECT_EQ(report->done, 0u);
  ASSERT_EQ(report->failed, 3u);
  for (const ImportFailure& f : report->failures)
    EXPECT_EQ(f.code, "collection_replaced") << f.id << ": " << f.message;
  expect_the_new_collection_untouched();
}

// The query was analysed with the old collection's settings: it is ranked against the collection
// it began with, not against the new one (of the same generation, 1).
TEST_F(CollectionIdentity, ASearchWhoseCollectionIsReplacedRanksAgainstTheOneItBeganWith) {
  replace_during_the_first_analysis();
  auto answer = catalog_->search("c", tosca_mesh("dog0"), MeshFormat::off, 3);
  ASSERT_TRUE(answer) << answer.error().message;
  EXPECT_EQ(answer->collection->uid, old_uid_);
  ASSERT_EQ(answer->ranked.size(), 1u);
  EXPECT_EQ(answer->collection->models.id(answer->ranked[0].index), "dog0");
  expect_the_new_collection_untouched();
}

TEST_F(CollectionIdentity, AWriteCarryingAnotherCollectionsVersionIsRefusedInItsTransaction) {
  const auto mesh = tosca_mesh("cat0");
  auto a = analyse_mesh_bytes(mesh, MeshFormat::off);
  ASSERT_TRUE(a);
  const CollectionVersion old = version_of(*index_->snapshot()->find("c"));
  ASSERT_TRUE(index_->delete_collection("c"));
  ASSERT_TRUE(index_->create_collection("c"));
  auto put = index_->put_model("c", {"cat0", "", mesh, MeshFormat::off, &*a}, true, old);
  ASSERT_FALSE(put);
  EXPECT_EQ(put.error().code, "collection_replaced");
  auto swapped = index_->replace_charts("c", CollectionSettings{}, old, {});
  ASSERT_FALSE(swapped);
  EXPECT_EQ(swapped.error().code, "collection_replaced");
  EXPECT_EQ(index_->snapshot()->find("c")->models.size(), 0u);
  EXPECT_EQ(index_->collection("c")->settings_generation, 1);
}

}  // namespace
}  // namespace reebdex
