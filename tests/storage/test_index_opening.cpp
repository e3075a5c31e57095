// Opening an index file writes nothing before the file is accepted (storage/index_opening.h),
// against real files: a snapshot restored beside the WAL of the file it replaced is refused with
// both files left byte for byte (and a WAL of the file itself is still replayed), another
// program's SQLite file and a newer schema are refused untouched (no WAL switch, no -wal file),
// an index of before the application id is accepted and marked, and the read-only opening of the
// commands that only read never creates, converts or writes a file, not even a -shm. A model
// damaged in the file is the file's own (its WAL is replayed); a WAL that damages a model the
// file has whole is refused.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "storage/index_file_identity.h"
#include "storage/model_index.h"
#include "storage/schema_migrations.h"
#include "support/model_index_fixture.h"
#include "support/raw_sql.h"
#include "support/snapshot_equality.h"

namespace reebdex {
namespace {

using namespace testing;
namespace fs = std::filesystem;

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

IndexOpenOptions read_only() {
  IndexOpenOptions options;
  options.create = false;
  options.read_only = true;
  return options;
}

class IndexOpeningTest : public ModelIndexTest {
 protected:
  // Runs `writes` on the index in a child process that then dies without closing it, as a
  // killed daemon does: its committed writes are in the -wal file only.
  template <class Writes>
  void write_and_die(const std::string& path, Writes&& writes) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      auto index = ModelIndex::open(path);
      _exit(index && writes(**index) ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    ASSERT_GT(fs::file_size(path + "-wal"), 0u);
  }

  void put(ModelIndex& index, const std::string& id) {
    ASSERT_TRUE(index.put_model("c", to_store(sample(id)), false)) << id;
  }
};

// The reviewer's case: `cp backup.db idx.db` while the old file's WAL lies beside it.
TEST_F(IndexOpeningTest, SnapshotRestoredBesideAStaleWalIsRefusedAndLeftAsItWas) {
  const std::string backup = file_for("backup");
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
    for (const char* id : {"cat0", "dog0", "sphere"}) put(*index, id);
    ASSERT_TRUE(index->write_copy(backup));
  }
  // The file moves on (checkpointed by clean closes), then a daemon dies with writes in its WAL.
  for (const char* id : {"horse0", "david0", "limbs2"}) {
    auto index = open_index();
    if (std::string(id) == "horse0") {
      ASSERT_TRUE(index->delete_model("c", "cat0"));
    }
    put(*index, id);
  }
  write_and_die(path_, [&](ModelIndex& index) {
    return index.delete_model("c", "dog0") && index.delete_model("c", "horse0") &&
           index.put_model("c", to_store(sample("limbs5")), false) &&
           index.put_model("c", to_store(sample("genus2")), false);
  });
  fs::copy_file(backup, path_, fs::copy_options::overwrite_existing);
  const std::string file = bytes_of(path_), wal = bytes_of(path_ + "-wal");

  Result<std::unique_ptr<ModelIndex>> opened = ModelIndex::open(path_);
  ASSERT_FALSE(opened) << "a stale WAL was replayed into the restored snapshot";
  EXPECT_EQ(opened.error().code, "storage_stale_wal");
  EXPECT_NE(opened.error().message.find("reebdex restore"), std::string::npos)
      << opened.error().message;
  EXPECT_EQ(bytes_of(path_), file);
  EXPECT_EQ(bytes_of(path_ + "-wal"), wal);
  EXPECT_FALSE(fs::exists(path_ + "-shm"));
  // The read-only opening of `reebdex collections` refuses it the same way.
  opened = ModelIndex::open(path_, read_only());
  ASSERT_FALSE(opened);
  EXPECT_EQ(opened.error().code, "storage_stale_wal");
  EXPECT_EQ(bytes_of(path_), file);
  EXPECT_EQ(bytes_of(path_ + "-wal"), wal);
}

// The WAL of a daemon that died belongs to its file: it is replayed, and the writes it holds
// are found, by the writer and by the read-only opening alike (the latter writing nothing).
constexpr const char* kDamageCat0 =
    "UPDATE charts SET area_ratio = area_ratio * 0.9 WHERE chart_index = 0 AND model_id = "
    "(SELECT id FROM models WHERE external_id = 'cat0')";

// The damage the file has without its WAL is its own: the WAL's writes are replayed, the model
// served as damaged (the review's start was refused, and its advice lost the writes).
TEST_F(IndexOpeningTest, AModelDamagedInTheFileDoesNotRefuseItsWal) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
    put(*index, "cat0");
  }
  sql_run(path_, kDamageCat0);
  write_and_die(path_, [&](ModelIndex& index) {
    return bool(index.put_model("c", to_store(sample("dog0")), false));
  });
  auto index = ModelIndex::open(path_);
  ASSERT_TRUE(index) << index.error().code << ": " << index.error().message;
  const auto c = (*index)->snapshot()->find("c");
  EXPECT_EQ(c->models.ids(), (std::vector<std::string>{"dog0"}));
  ASSERT_EQ(c->damaged.size(), 1u);
  EXPECT_EQ(c->damaged[0].id, "cat0");
}

// A WAL whose replay damages a model that is whole in the file alone does not belong to it.
TEST_F(IndexOpeningTest, AWalThatDamagesAWholeModelIsRefused) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
    put(*index, "cat0");
  }
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // the damage committed to the WAL, and the process gone without a checkpoint
    sqlite3* db = nullptr;
    if (sqlite3_open(path_.c_str(), &db) != SQLITE_OK) _exit(1);
    sqlite3_db_config(db, SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, nullptr);
    _exit(sqlite3_exec(db, kDamageCat0, nullptr, nullptr, nullptr) == SQLITE_OK ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  ASSERT_GT(fs::file_size(path_ + "-wal"), 0u);
  const std::string file = bytes_of(path_), wal = bytes_of(path_ + "-wal");
  auto opened = ModelIndex::open(path_);
  ASSERT_FALSE(opened);
  EXPECT_EQ(opened.error().code, "storage_stale_wal");
  EXPECT_NE(opened.error().message.find("whole without it: c/cat0"), std::string::npos)
      << opened.error().message;
  EXPECT_NE(opened.error().message.find("First keep both"), std::string::npos);
  EXPECT_NE(opened.error().message.find("--accept-wal"), std::string::npos);
  EXPECT_EQ(bytes_of(path_), file);
  EXPECT_EQ(bytes_of(path_ + "-wal"), wal);
  // The operator's way to keep the WAL's writes when it is the file's own after all.
  IndexOpenOptions accepting;
  accepting.accept_wal = true;
  auto accepted = ModelIndex::open(path_, accepting);
  ASSERT_TRUE(accepted) << accepted.error().message;
  const auto c = (*accepted)->snapshot()->find("c");
  ASSERT_EQ(c->damaged.size(), 1u);
  EXPECT_EQ(c->damaged[0].id, "cat0");
}

TEST_F(IndexOpeningTest, TheFilesOwnWalIsReplayed) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
    put(*index, "cat0");
  }
  write_and_die(path_, [&](ModelIndex& index) {
    return bool(index.put_model("c", to_store(sample("dog0")), false));
  });
  const std::string file = bytes_of(path_), wal = bytes_of(path_ + "-wal");
  {
    auto reader = ModelIndex::open(path_, read_only());
    ASSERT_TRUE(reader) << reader.error().code << ": " << reader.error().message;
    EXPECT_TRUE((*reader)->read_only());
    EXPECT_EQ((*reader)->snapshot()->find("c")->models.ids(),
              (std::vector<std::string>{"cat0", "dog0"}));
    EXPECT_EQ((*reader)->put_model("c", to_store(sample("sphere")), false).error().code,
              "read_only");
  }
  EXPECT_EQ(bytes_of(path_), file);
  EXPECT_EQ(bytes_of(path_ + "-wal"), wal);
  EXPECT_FALSE(fs::exists(path_ + "-shm"));
  auto index = open_index();
  ASSERT_TRUE(index);
  EXPECT_EQ(index->snapshot()->find("c")->models.ids(), (std::vector<std::string>{"cat0", "dog0"}));
  EXPECT_EQ(index->snapshot()->find("c")->damage_count(), 0);
}

TEST_F(IndexOpeningTest, AnotherProgramsSqliteFileIsRefusedUntouched) {
  std::ofstream(path_).close();  // sql_run opens existing files only
  sql_run(path_,
          "CREATE TABLE photos (id INTEGER PRIMARY KEY, name TEXT);"
          "INSERT INTO photos (name) VALUES ('beach')");
  const std::string before = bytes_of(path_);
  for (const IndexOpenOptions& options : {IndexOpenOptions{}, read_only()}) {
    Result<std::unique_ptr<ModelIndex>> opened = ModelIndex::open(path_, options);
    ASSERT_FALSE(opened);
    EXPECT_EQ(opened.error().code, "storage_foreign");
    EXPECT_NE(opened.error().message.find("photos"), std::string::npos) << opened.error().message;
  }
  EXPECT_EQ(bytes_of(path_), before);
  EXPECT_FALSE(fs::exists(path_ + "-wal"));
  // Nor is a file marked by another program adopted, even one with reebdex's tables.
  const std::string other = file_for("other");
  { ASSERT_TRUE(open_index(other)); }
  sql_run(other, "PRAGMA application_id = 1234");
  const std::string marked = bytes_of(other);
  Result<std::unique_ptr<ModelIndex>> opened = ModelIndex::open(other);
  ASSERT_FALSE(opened);
  EXPECT_EQ(opened.error().code, "storage_foreign");
  EXPECT_EQ(bytes_of(other), marked);
}

// Refused files are not switched to WAL first: the header's journal bytes stay as they were.
TEST_F(IndexOpeningTest, NewerSchemaIsRefusedByteForByte) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
  }
  sql_run(path_, "PRAGMA journal_mode = DELETE; PRAGMA user_version = 999");
  const std::string before = bytes_of(path_);
  ASSERT_EQ(before[18], 1) << "the file is in rollback mode before opening";
  Result<std::unique_ptr<ModelIndex>> opened = ModelIndex::open(path_);
  ASSERT_FALSE(opened);
  EXPECT_EQ(opened.error().code, "storage_corrupt");
  EXPECT_NE(opened.error().message.find("999"), std::string::npos);
  EXPECT_EQ(bytes_of(path_), before);
  EXPECT_FALSE(fs::exists(path_ + "-wal"));
}

TEST_F(IndexOpeningTest, NewFilesAreMarkedAndUnmarkedIndexesAreAdopted) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
    put(*index, "sphere");
  }
  EXPECT_EQ(sql_number(path_, "PRAGMA application_id"), std::int64_t(kReebdexApplicationId));
  // An index written before the mark (schema 1 to 3 had none).
  sql_run(path_, "PRAGMA application_id = 0");
  auto index = open_index();
  ASSERT_TRUE(index);
  EXPECT_EQ(index->snapshot()->find("c")->models.ids(), std::vector<std::string>{"sphere"});
  index.reset();
  EXPECT_EQ(sql_number(path_, "PRAGMA application_id"), std::int64_t(kReebdexApplicationId));
}

TEST_F(IndexOpeningTest, ReadOnlyOpeningNeverCreatesOrConvertsAFile) {
  Result<std::unique_ptr<ModelIndex>> opened = ModelIndex::open(path_, read_only());
  ASSERT_FALSE(opened);
  EXPECT_EQ(opened.error().code, "index_not_found");
  EXPECT_FALSE(fs::exists(path_));
  IndexOpenOptions existing;
  existing.create = false;  // reindex's
  EXPECT_EQ(ModelIndex::open(path_, existing).error().code, "index_not_found");
  EXPECT_FALSE(fs::exists(path_));
  // An older schema is not converted by a command that only reads.
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
  }
  sql_run(
      path_,
      "DROP TABLE model_checks; DROP TABLE aliases; ALTER TABLE charts DROP COLUMN lower_node; "
      "ALTER TABLE charts DROP COLUMN upper_node; DROP INDEX collections_by_uid; "
      "ALTER TABLE collections DROP COLUMN uid; DROP TABLE rigid_terms; PRAGMA user_version = 3");
  const std::string before = bytes_of(path_);
  opened = ModelIndex::open(path_, read_only());
  ASSERT_FALSE(opened);
  EXPECT_EQ(opened.error().code, "storage_outdated");
  EXPECT_EQ(bytes_of(path_), before);
  EXPECT_FALSE(fs::exists(path_ + "-wal"));
  EXPECT_FALSE(fs::exists(path_ + "-shm"));
}

TEST_F(IndexOpeningTest, ReadOnlyOpeningWritesNothingAndKeepsWritersOut) {
  {
    auto index = open_index();
    put_all(*index, "c");
  }
  const std::string before = bytes_of(path_);
  auto reader = ModelIndex::open(path_, read_only());
  ASSERT_TRUE(reader) << reader.error().message;
  EXPECT_EQ((*reader)->snapshot()->find("c")->models.size(), samples().size());
  EXPECT_EQ((*reader)->create_collection("d").error().code, "read_only");
  Result<std::unique_ptr<ModelIndex>> writer = ModelIndex::open(path_);
  ASSERT_FALSE(writer) << "a writer opened a file a reader holds";
  EXPECT_EQ(writer.error().code, "storage_busy");
  reader->reset();
  EXPECT_EQ(bytes_of(path_), before);
  EXPECT_FALSE(fs::exists(path_ + "-wal"));
  EXPECT_FALSE(fs::exists(path_ + "-shm"));
  // And a writer keeps readers out, in this process too.
  auto index = open_index();
  ASSERT_TRUE(index);
  EXPECT_EQ(ModelIndex::open(path_, read_only()).error().code, "storage_busy");
  EXPECT_EQ(ModelIndex::open(path_).error().code, "storage_busy");
  // The refused openings dropped none of the writer's locks (closing a plain descriptor of the
  // file would have): another process is still kept out.
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto other = ModelIndex::open(path_, read_only());
    _exit(!other && other.error().code == "storage_busy" ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << "another process opened a file this process's writer holds";
  EXPECT_TRUE(index->create_collection("d"));
}

// Through a symbolic link the file linked to is judged, with the WAL SQLite keeps beside it.
TEST_F(IndexOpeningTest, ALinkedIndexIsJudgedByTheFileItNames) {
  const std::string backup = file_for("backup"), link = file_for("link");
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("c"));
    put(*index, "cat0");
    ASSERT_TRUE(index->write_copy(backup));
  }
  for (const char* id : {"dog0", "horse0"}) {
    auto index = open_index();
    put(*index, id);
  }
  write_and_die(path_, [&](ModelIndex& index) {
    return index.delete_model("c", "cat0") && index.delete_model("c", "dog0") &&
           index.put_model("c", to_store(sample("limbs5")), false);
  });
  fs::copy_file(backup, path_, fs::copy_options::overwrite_existing);
  fs::create_symlink(path_, link);
  Result<std::unique_ptr<ModelIndex>> opened = ModelIndex::open(link);
  ASSERT_FALSE(opened) << "the WAL beside the linked file was replayed unchecked";
  EXPECT_EQ(opened.error().code, "storage_stale_wal");
}

}  // namespace
}  // namespace reebdex
