// `reebdex restore SNAPSHOT --db FILE` against real files and a real daemon: the reviewer's
// restore (a snapshot copied over an index whose daemon was killed, its WAL still beside it) is
// refused by every command with both files left as they were, and `reebdex restore` does it
// safely: the old file and its WAL moved aside, the snapshot's models served. A restore is
// refused while a daemon holds the file, and for a snapshot that is no index, and then changes
// nothing. Run as root over a service user's file, it keeps the file that user's; two restores in
// one second both keep what they replace; an index name near the file system's limit is restored.
#include <gtest/gtest.h>
#include <httplib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "support/command_run.h"
#include "support/daemon_process.h"
#include "support/http_testing.h"

namespace reebdex {
namespace {

using namespace testing;
namespace fs = std::filesystem;

const std::string kMeshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/";

int index_meshes(const std::string& db, const std::string& names) {
  std::string paths;
  for (std::size_t at = 0; at < names.size();) {
    const std::size_t end = std::min(names.find(' ', at), names.size());
    paths += " " + kMeshes + names.substr(at, end - at) + ".off";
    at = end + 1;
  }
  return run_reebdex("index --db " + db + " --collection c" + paths).exit_code;
}

std::string collections(const std::string& db) {
  return run_reebdex("collections --db " + db).out;
}

// An index and a snapshot of it; then the index moves on, and its daemon is killed with writes
// in its WAL.
struct MovedOnIndex {
  std::string db, backup;
};
MovedOnIndex index_killed_after_its_backup(const TempDir& dir) {
  MovedOnIndex files{dir.file("idx.db"), dir.file("backup.db")};
  EXPECT_EQ(index_meshes(files.db, "cat0 dog0 horse0"), 0);
  fs::copy_file(files.db, files.backup);  // a stopped daemon's file: a snapshot
  EXPECT_EQ(index_meshes(files.db, "cat1 dog1 horse5 david0"), 0);
  Daemon daemon({"--db", files.db, "--listen", "127.0.0.1:0"}, dir.file("daemon.log"));
  EXPECT_GT(daemon.port(), 0) << daemon.log();
  httplib::Client client("127.0.0.1", daemon.port());
  for (const char* id : {"cat0.off", "dog0.off", "horse5.off"})
    EXPECT_EQ(client.Delete("/v1/collections/c/models/" + std::string(id))->status, 204) << id;
  EXPECT_EQ(client
                .Put("/v1/collections/c/models/michael0?format=off",
                     read_file(kMeshes + "michael0.off"), "application/octet-stream")
                ->status,
            201);
  daemon.stop(SIGKILL);
  EXPECT_GT(fs::file_size(files.db + "-wal"), 0u);
  return files;
}

TEST(RestoreCommand, ACopiedSnapshotBesideAStaleWalIsRefusedAndRestoreDoesItSafely) {
  TempDir dir("reebdex-restore");
  const MovedOnIndex files = index_killed_after_its_backup(dir);
  fs::copy_file(files.backup, files.db, fs::copy_options::overwrite_existing);  // cp backup idx
  const std::string file = read_file(files.db), wal = read_file(files.db + "-wal");
  for (const std::string& command :
       {"collections --db " + files.db, "models --db " + files.db + " --collection c",
        "search --db " + files.db + " --collection c " + kMeshes + "cat2.off",
        "reindex --db " + files.db, "serve --listen 127.0.0.1:0 --db " + files.db}) {
    const CommandRun run = run_reebdex_with_stderr(command, 60);
    EXPECT_EQ(run.exit_code, 1) << command << ": " << run.err;
    EXPECT_NE(run.err.find("storage_stale_wal"), std::string::npos) << command << ": " << run.err;
    EXPECT_NE(run.err.find("reebdex restore"), std::string::npos) << run.err;
    EXPECT_EQ(read_file(files.db), file) << command;
    EXPECT_EQ(read_file(files.db + "-wal"), wal) << command;
  }

  const CommandRun restore =
      run_reebdex_with_stderr("restore " + files.backup + " --db " + files.db);
  ASSERT_EQ(restore.exit_code, 0) << restore.err;
  EXPECT_NE(restore.err.find("1 collections, 3 models"), std::string::npos) << restore.err;
  EXPECT_FALSE(fs::exists(files.db + "-wal"));
  int aside = 0;
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("idx.db.replaced-", 0) != 0) continue;
    ++aside;
    if (name.size() > 4 && name.substr(name.size() - 4) == "-wal") {
      EXPECT_EQ(read_file(entry.path().string()), wal);
    } else {
      EXPECT_EQ(read_file(entry.path().string()), file);
    }
  }
  EXPECT_EQ(aside, 2) << "the replaced file and its WAL, side by side";
  EXPECT_NE(collections(files.db).find("c\t3 models"), std::string::npos) << collections(files.db);
  Daemon daemon({"--db", files.db, "--listen", "127.0.0.1:0"}, dir.file("restored.log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  auto listed = httplib::Client("127.0.0.1", daemon.port()).Get("/v1/collections/c/models");
  ASSERT_TRUE(listed && listed->status == 200);
  EXPECT_NE(listed->body.find("cat0.off"), std::string::npos) << listed->body;
}

TEST(RestoreCommand, IsRefusedWhileADaemonHoldsTheFile) {
  TempDir dir("reebdex-restore");
  const std::string db = dir.file("idx.db"), backup = dir.file("backup.db");
  ASSERT_EQ(index_meshes(db, "cat0 dog0"), 0);
  fs::copy_file(db, backup);
  Daemon daemon({"--db", db, "--listen", "127.0.0.1:0"}, dir.file("daemon.log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  const std::string before = read_file(db);
  const CommandRun restore = run_reebdex_with_stderr("restore " + backup + " --db " + db);
  EXPECT_EQ(restore.exit_code, 1);
  EXPECT_NE(restore.err.find("storage_busy"), std::string::npos) << restore.err;
  EXPECT_NE(restore.err.find("stop the daemon"), std::string::npos) << restore.err;
  EXPECT_EQ(read_file(db), before);
  EXPECT_FALSE(fs::exists(db + ".restoring"));
}

TEST(RestoreCommand, ASnapshotThatIsNoIndexChangesNothing) {
  TempDir dir("reebdex-restore");
  const std::string db = dir.file("idx.db"), junk = dir.file("junk.db");
  ASSERT_EQ(index_meshes(db, "cat0"), 0);
  std::ofstream(junk) << std::string(4096, 'x');
  const std::string before = read_file(db);
  for (const std::string& snapshot : {junk, dir.file("missing.db")}) {
    const CommandRun restore = run_reebdex_with_stderr("restore " + snapshot + " --db " + db);
    EXPECT_EQ(restore.exit_code, 1) << snapshot;
    EXPECT_NE(restore.err.find(snapshot), std::string::npos) << restore.err;
    EXPECT_EQ(read_file(db), before);
  }
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 2) << "nothing left beside the index";
}

// The file itself, or a link to it, as the snapshot: refused before anything is copied (copying
// the file onto itself would also drop the lock that keeps a daemon out).
TEST(RestoreCommand, TheIndexItselfIsNoSnapshot) {
  TempDir dir("reebdex-restore");
  const std::string db = dir.file("idx.db"), link = dir.file("link.db");
  ASSERT_EQ(index_meshes(db, "cat0"), 0);
  fs::create_symlink(db, link);
  const std::string before = read_file(db);
  for (const std::string& snapshot : {db, link}) {
    const CommandRun restore = run_reebdex_with_stderr("restore " + snapshot + " --db " + db);
    EXPECT_EQ(restore.exit_code, 1) << snapshot;
    EXPECT_NE(restore.err.find("snapshot_is_index"), std::string::npos) << restore.err;
    EXPECT_EQ(read_file(db), before);
  }
}

// A FILE that is a link: the file it names is replaced (where SQLite keeps the WAL), the link
// stays a link.
TEST(RestoreCommand, ALinkedIndexIsRestoredWhereItsFileIs) {
  TempDir dir("reebdex-restore");
  const MovedOnIndex files = index_killed_after_its_backup(dir);
  const std::string link = dir.file("link.db");
  fs::create_symlink(files.db, link);
  const CommandRun restore = run_reebdex_with_stderr("restore " + files.backup + " --db " + link);
  ASSERT_EQ(restore.exit_code, 0) << restore.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_FALSE(fs::exists(files.db + "-wal")) << "the linked file's WAL was left beside it";
  EXPECT_NE(collections(link).find("c\t3 models"), std::string::npos) << collections(link);
}

// The review's restore as root left the index root's, and its daemon, started again as its user,
// served it read-only.
TEST(RestoreCommand, TheReplacedFilesOwnerAndGroupAreKept) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root, to give the index to another user";
  TempDir dir("reebdex-restore");
  const std::string db = dir.file("idx.db"), backup = dir.file("backup.db");
  ASSERT_EQ(index_meshes(db, "cat0 dog0"), 0);
  fs::copy_file(db, backup);
  ASSERT_EQ(::chown(db.c_str(), 65534, 65533), 0);
  const CommandRun restore = run_reebdex_with_stderr("restore " + backup + " --db " + db);
  ASSERT_EQ(restore.exit_code, 0) << restore.err;
  struct stat status {};
  ASSERT_EQ(::stat(db.c_str(), &status), 0);
  EXPECT_EQ(status.st_uid, 65534u);
  EXPECT_EQ(status.st_gid, 65533u);
}

// Each restore keeps the file it replaces under a name of its own: the review's second restore
// in one second was refused ("File exists").
TEST(RestoreCommand, TwoRestoresInOneSecondBothKeepWhatTheyReplace) {
  TempDir dir("reebdex-restore");
  const std::string db = dir.file("idx.db"), backup = dir.file("backup.db");
  ASSERT_EQ(index_meshes(db, "cat0 dog0"), 0);
  fs::copy_file(db, backup);
  for (int i = 0; i < 3; ++i) {
    const CommandRun restore = run_reebdex_with_stderr("restore " + backup + " --db " + db);
    EXPECT_EQ(restore.exit_code, 0) << i << ": " << restore.err;
  }
  int aside = 0;
  for (const auto& entry : fs::directory_iterator(dir.path()))
    aside += entry.path().filename().string().rfind("idx.db.replaced-", 0) == 0;
  EXPECT_EQ(aside, 3);
}

// 240 bytes of name: ".restoring-XXXXXX" and ".replaced-STAMP" after it would pass 255.
TEST(RestoreCommand, AnIndexWithALongNameIsRestored) {
  TempDir dir("reebdex-restore");
  const std::string db = dir.file(std::string(236, 'i') + ".db"), backup = dir.file("backup.db");
  ASSERT_EQ(index_meshes(db, "cat0 dog0"), 0);
  fs::copy_file(db, backup);
  const CommandRun restore = run_reebdex_with_stderr("restore " + backup + " --db " + db);
  ASSERT_EQ(restore.exit_code, 0) << restore.err;
  EXPECT_NE(collections(db).find("c\t2 models"), std::string::npos) << collections(db);
  int names = 0;
  for (const auto& entry : fs::directory_iterator(dir.path()))
    names += entry.path().filename().string().find(".replaced-") != std::string::npos;
  EXPECT_EQ(names, 1);
}

}  // namespace
}  // namespace reebdex
