// Import tasks on a real index with real TOSCA meshes: a cancelled task lets go of the meshes it
// never took (each cancelled import used to keep its whole body), and task ids are random, so
// that a daemon started again never gives an earlier task's id to another import.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <thread>

#include "catalog/catalog.h"
#include "catalog/import_tasks.h"
#include "support/catalog_fixture.h"
#include "support/http_testing.h"

namespace reebdex {
namespace {

using testing::tosca_mesh;

class ImportTasksTest : public testing::CatalogFixture {
 protected:
  void SetUp() override {
    CatalogFixture::SetUp();
    ASSERT_TRUE(catalog_->create_collection("c", {}));
  }
  static std::vector<ModelUpload> copies(std::size_t n, std::size_t* bytes) {
    const std::string mesh = tosca_mesh("cat0");
    std::vector<ModelUpload> out;
    for (std::size_t i = 0; i < n; ++i)
      out.push_back({"m" + std::to_string(i), "", mesh, MeshFormat::off});
    *bytes = n * mesh.size();
    return out;
  }
};

TEST_F(ImportTasksTest, ACancelledTaskHoldsNoMeshOnceEnded) {
  // The first analysis waits until the cancel has been asked for, so that the task ends with
  // all of its meshes but one never taken.
  std::atomic<bool> analysing{false}, go{false};
  open([&](std::string_view bytes, MeshFormat format, const AnalysisOptions& options, double* ms) {
    analysing = true;
    while (!go) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return analyse_at_once(bytes, format, options, ms);
  });
  ImportTasks tasks(*catalog_, 1);
  std::size_t sent = 0;
  auto started = tasks.start("c", copies(40, &sent));
  ASSERT_TRUE(started) << started.error().message;
  while (!analysing) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(tasks.held_bytes(), sent) << "the task holds its meshes while it runs";
  std::thread releaser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the cancel's flag is set
    go = true;
  });
  auto cancelled = tasks.cancel(started->id);
  releaser.join();
  ASSERT_TRUE(cancelled) << cancelled.error().message;
  ASSERT_EQ(cancelled->state, TaskState::cancelled);
  EXPECT_LT(cancelled->done, 40u);
  EXPECT_EQ(cancelled->total, 40u);
  EXPECT_EQ(tasks.held_bytes(), 0u) << "an ended task keeps only its report";
  EXPECT_EQ(tasks.report(started->id)->total, 40u);
}

TEST_F(ImportTasksTest, IdsAreRandomAndNotTheFormerCounters) {
  std::set<std::string> ids;
  for (int daemon = 0; daemon < 2; ++daemon) {  // as a daemon started again would
    ImportTasks tasks(*catalog_, 1);
    for (int i = 0; i < 3; ++i) {
      auto started = tasks.start("c", {});
      ASSERT_TRUE(started) << started.error().message;
      EXPECT_EQ(started->id.size(), std::string("import-").size() + 16) << started->id;
      EXPECT_EQ(started->id.rfind("import-", 0), 0u) << started->id;
      EXPECT_TRUE(ids.insert(started->id).second) << "reused: " << started->id;
    }
  }
  EXPECT_FALSE(ids.count("import-1"));
}

}  // namespace
}  // namespace reebdex
