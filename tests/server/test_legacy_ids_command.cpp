// Model ids an earlier version stored that no URL can name ("a/b", ".", ".."; imports took them
// before ids were held to one path segment), and such collection names: they stay readable, and
// `reebdex models --delete` and `reebdex collections --delete` delete them from the index file. The
// old ids are written with raw SQL, as the previous version would have stored them.
#include <gtest/gtest.h>

#include "storage/model_index.h"
#include "support/command_run.h"
#include "support/http_testing.h"
#include "support/raw_sql.h"

namespace reebdex::testing {
namespace {

TEST(LegacyIdsCommand, IdsNoURLCanNameAreListedAndDeletedFromTheCommandLine) {
  TempDir dir{"reebdex-legacy-ids"};
  const std::string db = dir.file("index.db");
  {
    auto index = ModelIndex::open(db);
    ASSERT_TRUE(index) << index.error().message;
    ASSERT_TRUE((*index)->create_collection("c"));
    const std::string bytes = tosca_mesh("cat0");
    auto analysis = analyse_mesh_bytes(bytes, MeshFormat::off);
    ASSERT_TRUE(analysis);
    for (const char* id : {"slash", "dot", "dots", "kept"})
      ASSERT_TRUE((*index)->put_model("c", {id, "", bytes, MeshFormat::off, &*analysis}, false));
  }
  sql_run(db,
          "UPDATE models SET external_id = 'a/b' WHERE external_id = 'slash'; "
          "UPDATE models SET external_id = '.' WHERE external_id = 'dot'; "
          "UPDATE models SET external_id = '..' WHERE external_id = 'dots'");
  const std::string listing = "models --db " + db + " --collection c";
  CommandRun run = run_reebdex_with_stderr(listing);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("a/b\t"), std::string::npos) << run.out;
  for (const char* id : {"a/b", ".", ".."}) {
    run = run_reebdex_with_stderr(listing + " --delete '" + id + "'");
    EXPECT_EQ(run.exit_code, 0) << id << ": " << run.err;
    EXPECT_NE(run.err.find(std::string("deleted model ") + id), std::string::npos) << run.err;
  }
  EXPECT_EQ(sql_number(db, "SELECT COUNT(*) FROM models"), 1);
  run = run_reebdex_with_stderr(listing + " --delete a/b");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("model_not_found"), std::string::npos) << run.err;
  // A collection name of that kind (`reebdex index --collection a/b` took it) goes the same way.
  sql_run(db, "UPDATE collections SET name = 'x/y' WHERE name = 'c'");
  run = run_reebdex_with_stderr("collections --db " + db + " --delete x/y");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("deleted collection x/y"), std::string::npos) << run.err;
  EXPECT_EQ(sql_number(db, "SELECT COUNT(*) FROM collections"), 0);
  EXPECT_EQ(sql_number(db, "SELECT COUNT(*) FROM models"), 0);
}

}  // namespace
}  // namespace reebdex::testing
