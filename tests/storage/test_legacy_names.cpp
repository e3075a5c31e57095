// Names stored before issue 10 refused the characters that disguise text (bidirectional
// controls, line separators, the byte order mark, noncharacters): such a collection or model
// must stay readable, replaceable and deletable, while no new one can be made. The old names are
// written into a real index file with raw SQL, as the previous version would have stored them.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/mesh/mesh_writing.h"
#include "core/pipeline/mesh_analysis.h"
#include "storage/model_index.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

namespace fs = std::filesystem;

const std::string kOldCollection = "zoo\xE2\x80\xAE";  // ends in U+202E
const std::string kOldId = "cat\xEF\xBB\xBF";          // ends in U+FEFF

void sql_run(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr), SQLITE_OK) << sql;
  sqlite3_bind_text(statement, 1, kOldCollection.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(statement, 2, kOldId.c_str(), -1, SQLITE_TRANSIENT);
  EXPECT_EQ(sqlite3_step(statement), SQLITE_DONE) << sqlite3_errmsg(db);
  sqlite3_finalize(statement);
  sqlite3_close(db);
}

TEST(LegacyNames, StoredDisguisedNamesStayUsableButNoNewOnesAreMade) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("legacy-names-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "index.db").string();
  const std::string bytes = off_text(shapes::limb(0, 16));
  Result<MeshAnalysis> analysis = analyse_mesh_bytes(bytes, MeshFormat::off);
  ASSERT_TRUE(analysis) << analysis.error().message;
  const ModelToStore old_model{kOldId, "cat", bytes, MeshFormat::off, &*analysis};
  {
    auto index = ModelIndex::open(path);
    ASSERT_TRUE(index);
    ASSERT_TRUE((*index)->create_collection("zoo"));
    ASSERT_TRUE(
        (*index)->put_model("zoo", {"cat", "cat", bytes, MeshFormat::off, &*analysis}, false));
  }
  sql_run(path, "UPDATE collections SET name = ?1 WHERE name = 'zoo' AND ?2 IS NOT NULL");
  sql_run(path, "UPDATE models SET external_id = ?2 WHERE external_id = 'cat' AND ?1 IS NOT NULL");

  auto index = ModelIndex::open(path);
  ASSERT_TRUE(index) << index.error().message;
  ModelIndex& i = **index;
  EXPECT_TRUE(i.collection(kOldCollection));
  EXPECT_TRUE(i.model(kOldCollection, kOldId));
  EXPECT_TRUE(i.mesh(kOldCollection, kOldId));
  std::int64_t total = 0;
  ASSERT_TRUE(i.models(kOldCollection, 0, 10, &total));
  EXPECT_EQ(total, 1);
  // Replaced (as reindex does) and then deleted.
  Result<ModelSummary> replaced = i.put_model(kOldCollection, old_model, true);
  ASSERT_TRUE(replaced) << replaced.error().message;
  EXPECT_TRUE(replaced->replaced);
  // New names are held to the strict rule: a new model, a new collection.
  const ModelToStore new_model{"dog\xE2\x80\xAE", "dog", bytes, MeshFormat::off, &*analysis};
  Result<ModelSummary> refused = i.put_model(kOldCollection, new_model, true);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, "invalid_name");
  const ModelToStore new_label{"dog", "dog\xE2\x80\xA8", bytes, MeshFormat::off, &*analysis};
  EXPECT_FALSE(i.put_model(kOldCollection, new_label, false));
  EXPECT_FALSE(i.create_collection("new\xE2\x80\xAE"));
  EXPECT_TRUE(i.delete_model(kOldCollection, kOldId));
  EXPECT_TRUE(i.delete_collection(kOldCollection));
  index->reset();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace reebdex
