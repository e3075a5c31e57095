// The schema's forward migrations keyed by PRAGMA user_version: an empty file is brought to the
// latest version with all four tables; migrating again changes nothing; a version newer than
// this build knows is "storage_corrupt" (also through ModelIndex::open); a later migration keeps
// the rows of earlier versions; a failing migration is rolled back whole and leaves the
// previous version in place.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <vector>

#include "storage/model_index.h"
#include "storage/schema_migrations.h"

namespace reebdex {
namespace {

class SchemaMigrations : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = ::testing::TempDir() + "reebdex_migrations_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".db";
    remove_files();
  }
  void TearDown() override { remove_files(); }
  void remove_files() {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"})
      std::filesystem::remove(path_ + suffix);
  }
  SqliteConnection connect() {
    Result<SqliteConnection> c = SqliteConnection::open(path_);
    EXPECT_TRUE(c) << c.error().message;
    return std::move(*c);
  }
  static std::int64_t number(SqliteConnection& c, const std::string& sql) {
    Result<std::string> text = c.query_text(sql);
    EXPECT_TRUE(text) << sql << ": " << text.error().message;
    return text ? std::stoll(*text) : -1;
  }
  static bool has_table(SqliteConnection& c, const std::string& name) {
    return number(c, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = '" + name +
                         "'") == 1;
  }
  std::string path_;
};

TEST_F(SchemaMigrations, EmptyFileGoesToTheLatestVersion) {
  SqliteConnection c = connect();
  Result<int> found = migrate_schema(c, schema_migrations());
  ASSERT_TRUE(found) << found.error().message;
  EXPECT_EQ(*found, 0);
  EXPECT_GE(latest_schema_version(), 1);
  EXPECT_EQ(number(c, "PRAGMA user_version"), latest_schema_version());
  for (const char* table : {"collections", "models", "charts", "collection_settings"})
    EXPECT_TRUE(has_table(c, table));
}

TEST_F(SchemaMigrations, MigratingTheLatestVersionChangesNothing) {
  SqliteConnection c = connect();
  ASSERT_TRUE(migrate_schema(c, schema_migrations()));
  ASSERT_TRUE(c.execute("INSERT INTO collections (name, created_at) VALUES ('kept', 'now')"));
  Result<int> again = migrate_schema(c, schema_migrations());
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(*again, latest_schema_version());
  EXPECT_EQ(number(c, "SELECT COUNT(*) FROM collections"), 1);
}

TEST_F(SchemaMigrations, NewerVersionIsCorrupt) {
  {
    SqliteConnection c = connect();
    ASSERT_TRUE(migrate_schema(c, schema_migrations()));
    ASSERT_TRUE(c.execute("PRAGMA user_version = " + std::to_string(latest_schema_version() + 1)));
    Result<int> found = migrate_schema(c, schema_migrations());
    ASSERT_FALSE(found);
    EXPECT_EQ(found.error().code, "storage_corrupt");
    EXPECT_NE(found.error().message.find("newer"), std::string::npos) << found.error().message;
  }
  auto index = ModelIndex::open(path_);
  ASSERT_FALSE(index);
  EXPECT_EQ(index.error().code, "storage_corrupt");
}

TEST_F(SchemaMigrations, LaterMigrationKeepsEarlierRows) {
  std::vector<SchemaMigration> migrations(schema_migrations().begin(), schema_migrations().end());
  SqliteConnection c = connect();
  ASSERT_TRUE(migrate_schema(c, migrations));
  ASSERT_TRUE(c.execute("INSERT INTO collections (name, created_at) VALUES ('kept', 'now')"));
  migrations.push_back({"a note on collections",
                        "ALTER TABLE collections ADD COLUMN note TEXT NOT NULL DEFAULT 'none'"});
  Result<int> found = migrate_schema(c, migrations);
  ASSERT_TRUE(found) << found.error().message;
  EXPECT_EQ(*found, latest_schema_version());
  EXPECT_EQ(number(c, "PRAGMA user_version"), latest_schema_version() + 1);
  Result<std::string> note = c.query_text("SELECT note FROM collections WHERE name = 'kept'");
  ASSERT_TRUE(note) << note.error().message;
  EXPECT_EQ(*note, "none");
}

// Migration 8 on a file of version 7 (a file of this version with its uids and rigid terms taken
// out, as version 7 wrote it): each collection gets an identity of 32 hex digits, its own, which
// the index keeps as it opens; a collection made afterwards gets a new one.
TEST_F(SchemaMigrations, Version7CollectionsGetUidsOfTheirOwn) {
  {
    auto index = ModelIndex::open(path_);
    ASSERT_TRUE(index) << index.error().message;
    ASSERT_TRUE((*index)->create_collection("a"));
    ASSERT_TRUE((*index)->create_collection("b"));
  }
  {
    SqliteConnection c = connect();
    ASSERT_TRUE(
        c.execute("DROP INDEX collections_by_uid; ALTER TABLE collections DROP COLUMN uid; "
                  "DROP TABLE rigid_terms; PRAGMA user_version = 7"));
    Result<int> found = migrate_schema(c, schema_migrations());
    ASSERT_TRUE(found) << found.error().message;
    EXPECT_EQ(*found, 7);
    EXPECT_EQ(number(c, "PRAGMA user_version"), latest_schema_version());
    EXPECT_TRUE(has_table(c, "rigid_terms"));
    EXPECT_EQ(number(c,
                     "SELECT COUNT(DISTINCT uid) FROM collections WHERE length(uid) = 32 AND "
                     "uid NOT GLOB '*[^0-9a-f]*'"),
              2);
  }
  auto index = ModelIndex::open(path_);
  ASSERT_TRUE(index) << index.error().message;
  const std::string a = (*index)->collection("a")->uid, b = (*index)->collection("b")->uid;
  EXPECT_EQ(a.size(), 32u);
  EXPECT_NE(a, b);
  EXPECT_EQ((*index)->snapshot()->find("a")->uid, a);
  ASSERT_TRUE((*index)->delete_collection("a"));
  ASSERT_TRUE((*index)->create_collection("a"));
  const std::string again = (*index)->collection("a")->uid;
  EXPECT_EQ(again.size(), 32u);
  EXPECT_NE(again, a);
  EXPECT_NE(again, b);
}

TEST_F(SchemaMigrations, FailingMigrationIsRolledBackWhole) {
  std::vector<SchemaMigration> migrations(schema_migrations().begin(), schema_migrations().end());
  SqliteConnection c = connect();
  ASSERT_TRUE(migrate_schema(c, migrations));
  migrations.push_back(
      {"half done", "CREATE TABLE extra (x); INSERT INTO no_such_table VALUES (1)"});
  Result<int> found = migrate_schema(c, migrations);
  ASSERT_FALSE(found);
  EXPECT_EQ(found.error().code, "storage_error");
  EXPECT_NE(found.error().message.find("half done"), std::string::npos) << found.error().message;
  EXPECT_EQ(number(c, "PRAGMA user_version"), latest_schema_version());
  EXPECT_FALSE(has_table(c, "extra"));
  EXPECT_TRUE(c.in_autocommit());
}

}  // namespace
}  // namespace reebdex
