// Alias writes (storage/alias_writes.h) on a real index file: an alias is published with the
// snapshot (readers holding the old one keep the old target), shares every collection, is kept
// across reopening and by a read-only opening, and a refused write leaves rows and snapshot as
// they were. A schema-4 file migrates to 5 with an empty aliases table.
#include <gtest/gtest.h>

#include "storage/schema_migrations.h"
#include "support/model_index_fixture.h"
#include "support/raw_sql.h"

namespace reebdex::testing {
namespace {

using AliasWrites = ModelIndexTest;

TEST_F(AliasWrites, AnAliasIsPublishedAtomicallyAndKept) {
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("v1"));
  ASSERT_TRUE(index->create_collection("v2"));
  ASSERT_TRUE(index->put_model("v1", to_store(sample("cat0")), false));
  const auto before = index->snapshot();
  auto made = index->put_alias("live", "v1");
  ASSERT_TRUE(made) << made.error().message;
  EXPECT_TRUE(made->created);
  const auto first = index->snapshot();
  EXPECT_EQ(first->resolve("live"), "v1");
  EXPECT_EQ(first->resolve("v2"), "v2");
  EXPECT_EQ(before->resolve("live"), "live");        // the old snapshot never changes
  EXPECT_EQ(first->find("v1"), before->find("v1"));  // the collections are shared
  auto moved = index->put_alias("live", "v2");
  ASSERT_TRUE(moved);
  EXPECT_FALSE(moved->created);
  EXPECT_EQ(first->resolve("live"), "v1");
  EXPECT_EQ(index->snapshot()->resolve("live"), "v2");
  index.reset();

  index = open_index();
  EXPECT_EQ(index->snapshot()->aliases, (std::map<std::string, std::string>{{"live", "v2"}}));
  index.reset();
  IndexOpenOptions read_only;
  read_only.read_only = true;
  auto reader = ModelIndex::open(path_, read_only);
  ASSERT_TRUE(reader) << reader.error().message;
  EXPECT_EQ((*reader)->snapshot()->resolve("live"), "v2");
  EXPECT_EQ((*reader)->put_alias("other", "v1").error().code, "read_only");
}

TEST_F(AliasWrites, RefusedWritesLeaveEverythingAsItWas) {
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("v1"));
  ASSERT_TRUE(index->put_alias("live", "v1"));
  const auto snapshot = index->snapshot();
  EXPECT_EQ(index->put_alias("v1", "v1").error().code, "name_in_use");
  EXPECT_EQ(index->create_collection("live").error().code, "name_in_use");
  EXPECT_EQ(index->put_alias("other", "missing").error().code, "collection_not_found");
  EXPECT_EQ(index->put_alias("", "v1").error().code, "invalid_name");
  EXPECT_EQ(index->delete_collection("v1").error().code, "collection_aliased");
  EXPECT_EQ(index->delete_alias("missing").error().code, "alias_not_found");
  EXPECT_EQ(index->snapshot(), snapshot);  // nothing published
  index.reset();
  EXPECT_EQ(sql_number(path_, "SELECT count(*) FROM aliases"), 1);
  EXPECT_EQ(sql_number(path_, "SELECT count(*) FROM collections"), 1);
  index = open_index();
  ASSERT_TRUE(index->delete_alias("live"));
  EXPECT_TRUE(index->snapshot()->aliases.empty());
  EXPECT_TRUE(index->delete_collection("v1"));
}

TEST_F(AliasWrites, ASchemaFourFileGetsTheAliasesTable) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
  }
  sql_run(
      path_,
      "DROP TABLE aliases; DROP TABLE thumbnails; DROP TABLE payloads; "
      "DROP INDEX models_by_content; ALTER TABLE charts DROP COLUMN lower_node; "
      "ALTER TABLE charts DROP COLUMN upper_node; DROP INDEX collections_by_uid; "
      "ALTER TABLE collections DROP COLUMN uid; DROP TABLE rigid_terms; PRAGMA user_version = 4");
  {
    auto index = open_index();
    ASSERT_TRUE(index);
    EXPECT_TRUE(index->put_alias("live", "c"));
  }
  EXPECT_EQ(sql_number(path_, "PRAGMA user_version"), latest_schema_version());
  EXPECT_EQ(sql_number(path_, "SELECT count(*) FROM aliases"), 1);
}

}  // namespace
}  // namespace reebdex::testing
