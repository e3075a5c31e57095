// An index on a read-only mount, and a read-only index file, against the real binary: the
// commands that read work (they failed with "disk I/O error"), `serve` serves searches and
// refuses writes with 403 read_only, and `index` and `reindex` say the file cannot be written;
// on a read-only mount, `serve` says its charts are on the heap (no file beside the index).
// Making a file or mount read-only for root takes privileges (a bind mount, chattr +i): a
// machine without them skips, saying so.
#include <gtest/gtest.h>
#include <httplib.h>

#include <cstdlib>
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

int shell(const std::string& line) {
  return std::system((line + " >/dev/null 2>&1").c_str());
}

class ReadOnlyIndex : public ::testing::Test {
 protected:
  void SetUp() override {
    db_ = dir_.file("idx.db");
    ASSERT_EQ(run_reebdex("index --db " + db_ + " --collection c " + kMeshes + "cat0.off " +
                          kMeshes + "dog0.off")
                  .exit_code,
              0);
  }
  void TearDown() override {
    if (!mount_.empty()) shell("umount " + mount_);
    if (immutable_) shell("chattr -i " + db_);
  }

  // The index seen through a read-only bind mount of its folder; "" if not permitted here.
  std::string read_only_mount() {
    mount_ = dir_.file("mount");
    fs::create_directories(mount_);
    if (shell("mount --bind " + dir_.path().string() + " " + mount_) != 0 ||
        shell("mount -o remount,bind,ro " + mount_) != 0) {
      shell("umount " + mount_);
      mount_.clear();
      return "";
    }
    return mount_ + "/idx.db";
  }

  // Every reading command works on `db`, and the writing ones say why they cannot.
  void expect_read_only_behaviour(const std::string& db) {
    const CommandRun listed = run_reebdex_with_stderr("collections --db " + db);
    EXPECT_EQ(listed.exit_code, 0) << listed.err;
    EXPECT_NE(listed.out.find("c\t2 models"), std::string::npos) << listed.out << listed.err;
    const CommandRun found = run_reebdex_with_stderr("search --db " + db + " --collection c -k 1 " +
                                                     kMeshes + "cat2.off");
    EXPECT_EQ(found.exit_code, 0) << found.err;
    EXPECT_NE(found.out.find("cat0"), std::string::npos) << found.out;
    for (const std::string& write :
         {"index --db " + db + " --collection c " + kMeshes + "horse0.off", "reindex --db " + db}) {
      const CommandRun refused = run_reebdex_with_stderr(write);
      EXPECT_EQ(refused.exit_code, 1) << write;
      EXPECT_NE(refused.err.find("cannot be written"), std::string::npos)
          << write << ": " << refused.err;
    }
    Daemon daemon({"--db", db, "--listen", "127.0.0.1:0"}, dir_.file("daemon.log"));
    ASSERT_GT(daemon.port(), 0) << daemon.log();
    daemon_log_ = daemon.log();  // the opening's report is written before it listens
    EXPECT_NE(daemon.log().find("serving it read-only"), std::string::npos) << daemon.log();
    httplib::Client client("127.0.0.1", daemon.port());
    auto search = client.Post("/v1/collections/c/search?format=off&k=1",
                              read_file(kMeshes + "cat2.off"), "application/octet-stream");
    ASSERT_TRUE(search);
    EXPECT_EQ(search->status, 200) << search->body;
    auto put = client.Put("/v1/collections/c/models/horse0?format=off",
                          read_file(kMeshes + "horse0.off"), "application/octet-stream");
    ASSERT_TRUE(put);
    EXPECT_EQ(put->status, 403) << put->body;
    EXPECT_EQ(error_code(put), "read_only");
    auto removed = client.Delete("/v1/collections/c/models/cat0.off");
    ASSERT_TRUE(removed);
    EXPECT_EQ(removed->status, 403);
  }

  TempDir dir_{"reebdex-read-only"};
  std::string db_, mount_, daemon_log_;
  bool immutable_ = false;
};

TEST_F(ReadOnlyIndex, OnAReadOnlyMount) {
  const std::string db = read_only_mount();
  if (db.empty()) GTEST_SKIP() << "no permission for a read-only bind mount on this machine";
  const std::string before = read_file(db_);
  expect_read_only_behaviour(db);
  EXPECT_NE(daemon_log_.find("KiB of its charts are on the heap, not in a file beside"),
            std::string::npos)
      << daemon_log_;
  EXPECT_EQ(read_file(db_), before);
  EXPECT_FALSE(fs::exists(db_ + "-wal"));
}

TEST_F(ReadOnlyIndex, AReadOnlyFile) {
  if (::geteuid() == 0) {
    if (shell("chattr +i " + db_) != 0) GTEST_SKIP() << "chattr +i is not permitted here";
    immutable_ = true;
  } else {
    fs::permissions(db_, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  }
  const std::string before = read_file(db_);
  expect_read_only_behaviour(db_);
  EXPECT_EQ(read_file(db_), before);
}

}  // namespace
}  // namespace reebdex
