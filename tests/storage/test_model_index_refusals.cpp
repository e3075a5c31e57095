// What a ModelIndex refuses, and what a refused or failed write leaves (real SQLite files, real
// analyses): damaged chart rows, future schemas, files that are no database, unopenable paths and
// a second connection (in this process or another) are refused at open; a write that fails,
// even half-way, leaves rows and snapshot as they were.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <memory>
#include <string>

#include "core/pipeline/analysis_chart_set.h"
#include "storage/model_index.h"
#include "storage/schema_migrations.h"
#include "support/model_index_fixture.h"
#include "support/raw_sql.h"
#include "support/snapshot_equality.h"

namespace reebdex {
namespace {

using namespace testing;

// --- refusals at open ----------------------------------------------------------------------------

TEST_F(ModelIndexTest, NewFileGetsTheLatestSchemaVersion) {
  { ASSERT_TRUE(open_index()); }
  EXPECT_EQ(sql_number(path_, "PRAGMA user_version"), latest_schema_version());
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table'"), 11);
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'trigger'"), 24);
}

TEST_F(ModelIndexTest, ShortenedChartBlobLeavesItsModelOut) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
    ASSERT_TRUE(index->put_model("c", to_store(sample("horse0")), false));
  }
  sql_run(path_, "UPDATE charts SET samples = substr(samples, 1, 255) WHERE chart_index = 1");
  EXPECT_EQ(sql_number(path_, "SELECT length(samples) FROM charts WHERE chart_index = 1"), 255);
  auto index = open_index();
  ASSERT_TRUE(index);
  const auto c = index->snapshot()->find("c");
  EXPECT_TRUE(c->models.size() == 0);
  ASSERT_EQ(c->damaged.size(), 1u);
  EXPECT_EQ(c->damaged[0].id, "horse0");
  EXPECT_NE(c->damaged[0].reason.find("255"), std::string::npos) << c->damaged[0].reason;
}

TEST_F(ModelIndexTest, GappedChartIndicesLeaveTheirModelOut) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
    ASSERT_TRUE(index->put_model("c", to_store(sample("limbs3")), false));
  }
  sql_run(path_, "DELETE FROM charts WHERE chart_index = 0");
  auto index = open_index();
  ASSERT_TRUE(index);
  EXPECT_TRUE(index->snapshot()->find("c")->models.size() == 0);
  EXPECT_EQ(index->snapshot()->find("c")->damage_count(), 1);
}

TEST_F(ModelIndexTest, FutureSchemaVersionIsCorruptAtOpen) {
  { ASSERT_TRUE(open_index()); }
  sql_run(path_, "PRAGMA user_version = 99");
  Result<std::unique_ptr<ModelIndex>> index = ModelIndex::open(path_);
  ASSERT_FALSE(index);
  EXPECT_EQ(index.error().code, "storage_corrupt");
}

TEST_F(ModelIndexTest, FileThatIsNotADatabaseIsCorrupt) {
  std::ofstream(path_) << std::string(8192, 'x');
  Result<std::unique_ptr<ModelIndex>> index = ModelIndex::open(path_);
  ASSERT_FALSE(index);
  EXPECT_EQ(index.error().code, "storage_corrupt");
}

TEST_F(ModelIndexTest, UnopenablePathIsAStorageError) {
  Result<std::unique_ptr<ModelIndex>> index =
      ModelIndex::open(::testing::TempDir() + "no-such-directory-for-reebdex/index.db");
  ASSERT_FALSE(index);
  EXPECT_EQ(index.error().code, "storage_error");
  EXPECT_NE(index.error().message.find("no-such-directory"), std::string::npos);
}

TEST_F(ModelIndexTest, SecondConnectionToTheFileIsRefused) {
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("c"));
  Result<std::unique_ptr<ModelIndex>> second = ModelIndex::open(path_);
  ASSERT_FALSE(second);
  EXPECT_EQ(second.error().code, "storage_busy");
  EXPECT_NE(second.error().message.find("in use"), std::string::npos) << second.error().message;
  // Nor can a raw connection read behind the index's back.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path_.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  EXPECT_NE(sqlite3_exec(db, "SELECT COUNT(*) FROM collections", nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  EXPECT_TRUE(index->put_model("c", to_store(sample("sphere")), false));  // the first still works
}

// The lock is the file's, not the process's: a daemon elsewhere keeps a CLI run out.
TEST_F(ModelIndexTest, AnotherProcessHoldingTheFileKeepsThisOneOut) {
  { ASSERT_TRUE(open_index()); }
  int opened[2], finish[2];
  ASSERT_EQ(pipe(opened), 0);
  ASSERT_EQ(pipe(finish), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto index = ModelIndex::open(path_);
    const char ok = index ? 'y' : 'n';
    (void)!write(opened[1], &ok, 1);
    char done = 0;
    (void)!read(finish[0], &done, 1);
    _exit(0);
  }
  char ok = 0;
  ASSERT_EQ(read(opened[0], &ok, 1), 1);
  ASSERT_EQ(ok, 'y');
  Result<std::unique_ptr<ModelIndex>> refused = ModelIndex::open(path_);
  const char done = 'd';
  (void)!write(finish[1], &done, 1);
  int status = 0;
  waitpid(child, &status, 0);
  for (int fd : {opened[0], opened[1], finish[0], finish[1]}) close(fd);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, "storage_busy");
  EXPECT_NE(refused.error().message.find("in use"), std::string::npos);
  EXPECT_TRUE(open_index());  // free again once the other process has gone
}

// --- failed writes -------------------------------------------------------------------------------

TEST_F(ModelIndexTest, WriteToAMissingCollectionChangesNothing) {
  auto index = open_index();
  put_all(*index, "c");
  const auto before = index->snapshot();
  Result<ModelSummary> put = index->put_model("missing", to_store(sample("cat0")), false);
  ASSERT_FALSE(put);
  EXPECT_EQ(put.error().code, "collection_not_found");
  EXPECT_EQ(index->snapshot(), before);
  index.reset();
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM models"), std::int64_t(samples().size()));
}

// A trigger makes the third chart insert fail: the model row and two charts are already
// written inside the transaction when the write fails, so only a rollback restores the file.
TEST_F(ModelIndexTest, WriteFailingHalfWayIsRolledBackWhole) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
    ASSERT_TRUE(index->put_model("c", to_store(sample("cat0"), "kept", "old"), false));
  }
  const std::int64_t charts_before = sql_number(path_, "SELECT COUNT(*) FROM charts");
  sql_run(path_,
          "CREATE TRIGGER fail_third_chart BEFORE INSERT ON charts WHEN NEW.chart_index = 2 "
          "BEGIN SELECT RAISE(ABORT, 'simulated failure'); END");
  {
    auto index = open_index();
    const auto before = index->snapshot();
    ASSERT_GE(sample("dog0").analysis.signature.charts.size(), 3u);
    Result<ModelSummary> added = index->put_model("c", to_store(sample("dog0"), "new", "x"), false);
    ASSERT_FALSE(added);
    EXPECT_EQ(added.error().code, "storage_error");
    EXPECT_NE(added.error().message.find("simulated failure"), std::string::npos)
        << added.error().message;
    Result<ModelSummary> replaced =
        index->put_model("c", to_store(sample("dog0"), "kept", "new"), true);
    ASSERT_FALSE(replaced);
    EXPECT_EQ(index->snapshot(), before);  // nothing published
    EXPECT_EQ(index->model("c", "new").error().code, "model_not_found");
    EXPECT_EQ(index->model("c", "kept")->label, "old");
    EXPECT_EQ(index->mesh("c", "kept")->bytes, sample("cat0").bytes);
    EXPECT_EQ(index->collection("c")->models, 1);
    // The connection is usable after the rollback.
    ASSERT_TRUE(index->create_collection("after"));
  }
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM models"), 1);
  EXPECT_EQ(sql_number(path_, "SELECT COUNT(*) FROM charts"), charts_before);
  sql_run(path_, "DROP TRIGGER fail_third_chart");
  auto index = open_index();
  EXPECT_TRUE(same_set(index->snapshot()->find("c")->models.charts(0),
                       analysis_chart_set(sample("cat0").analysis)));
}

}  // namespace
}  // namespace reebdex
