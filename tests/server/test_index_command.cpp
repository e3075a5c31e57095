// Bulk indexing and search from the command line, on a real SQLite file and real meshes:
// held-back poses find their class first, re-running skips unchanged files, failures are
// summarised with a non-zero exit, entries that cannot be read are failures the walk goes past,
// and reindex recomputes everything from the stored meshes.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "storage/model_check_table.h"
#include "support/command_run.h"
#include "support/raw_sql.h"

namespace {

namespace fs = std::filesystem;
using reebdex::testing::run_reebdex;
using reebdex::testing::run_reebdex_with_stderr;

const std::string kMeshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes";

std::string class_of(const std::string& name) {
  return name.substr(0, name.find_first_of("0123456789"));
}

// A folder with some TOSCA meshes of three classes and their labels; the poses held back for
// querying are cat3, horse7 and michael3.
class IndexCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("index-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "meshes" / "sub");
    std::ofstream labels(dir_ / "labels.csv");
    labels << "file,class\n";
    for (const char* name : {"cat0", "cat1", "cat2", "horse0", "horse5", "horse6", "michael0",
                             "michael1", "michael2"}) {
      const std::string file = std::string(name) + ".off";
      const fs::path target = dir_ / "meshes" / (name[0] == 'h' ? "sub/" + file : file);
      fs::copy_file(kMeshes + "/" + file, target);
      labels << file << ',' << class_of(name) << '\n';
    }
    db_ = (dir_ / "index.db").string();
  }
  // rm, not fs::remove_all: a test leaves a folder deeper than PATH_MAX, and one locked.
  void TearDown() override {
    std::error_code ignored;
    fs::permissions(dir_ / "meshes" / "locked", fs::perms::owner_all, ignored);
    EXPECT_EQ(std::system(("rm -rf '" + dir_.string() + "'").c_str()), 0);
  }

  std::string index_args() const {
    return "index --db " + db_ + " --collection tosca --labels " + (dir_ / "labels.csv").string() +
           " " + (dir_ / "meshes").string();
  }

  fs::path dir_;
  std::string db_;
};

TEST_F(IndexCommand, HeldBackPosesFindTheirClassFirst) {
  ASSERT_EQ(run_reebdex(index_args()).exit_code, 0);
  for (const char* query : {"cat3", "horse7", "michael3"}) {
    const auto r = run_reebdex("search --db " + db_ + " --collection tosca -k 3 --json " + kMeshes +
                               "/" + query + ".off");
    ASSERT_EQ(r.exit_code, 0) << query;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["results"].size(), 3u);
    EXPECT_EQ(j["results"][0]["label"], class_of(query)) << query;
    EXPECT_FALSE(j["results"][0]["matches"].empty());
    EXPECT_GT(j["results"][0]["rigid"].get<double>(), 0) << query;
    EXPECT_GT(j["weights"]["rigid_weight"].get<double>(), 0) << query;
    EXPECT_FALSE(j["weights"]["agreement"].is_null()) << query;
  }
  // The table gives the distance and its three parts, the spectral and rigid ones numbers, and
  // what it was ranked with (the default ranking, auto, with the agreement that chose it).
  const auto table =
      run_reebdex("search --db " + db_ + " --collection tosca -k 1 " + kMeshes + "/cat3.off");
  ASSERT_EQ(table.exit_code, 0);
  EXPECT_NE(table.out.find("| rank | id | label | distance | rcu | spectral | rigid |"),
            std::string::npos)
      << table.out;
  EXPECT_EQ(table.out.find(" - |"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("ranking auto: rigid_weight "), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("(agreement intrinsic "), std::string::npos) << table.out;
}

// A collection made with ranking fused and its own rigid weight ranks with that weight
// (no agreement measured), and the listing says how each collection ranks.
TEST_F(IndexCommand, FusedWithARigidWeightOfItsOwn) {
  ASSERT_EQ(run_reebdex(index_args() + " --ranking fused --rigid-weight 0.3").exit_code, 0);
  const auto r = run_reebdex("search --db " + db_ + " --collection tosca -k 2 --json " + kMeshes +
                             "/cat3.off");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["weights"]["rigid_weight"], 0.3);
  EXPECT_TRUE(j["weights"]["agreement"].is_null());
  const auto collections = run_reebdex("collections --db " + db_);
  EXPECT_NE(collections.out.find("tosca\t9 models"), std::string::npos) << collections.out;
  EXPECT_NE(collections.out.find("\tranking fused\n"), std::string::npos) << collections.out;
}

// A stored label that is not UTF-8 (new labels must be UTF-8, but an index written before that
// rule keeps its labels: storage/test_legacy_names) once aborted search --json: written with
// U+FFFD in place of the bad byte.
TEST_F(IndexCommand, SearchJsonWithAStoredLabelThatIsNotUtf8) {
  ASSERT_EQ(run_reebdex("index --db " + db_ + " --collection latin " +
                        (dir_ / "meshes" / "cat0.off").string())
                .exit_code,
            0);
  // A label stored so by an older reebdex: its checksum made as the version-4 migration makes
  // those of older rows (otherwise the model would rightly load as damaged).
  reebdex::testing::sql_run(db_,
                            "UPDATE models SET label = CAST(X'6368E9767265' AS TEXT);"
                            "DELETE FROM model_checks");
  {
    auto connection = reebdex::SqliteConnection::open(db_);
    ASSERT_TRUE(connection && reebdex::fill_model_checks(*connection));
  }
  const auto r = run_reebdex("search --db " + db_ + " --collection latin -k 1 --json " + kMeshes +
                             "/cat3.off");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_TRUE(j.is_object()) << r.out;
  ASSERT_EQ(j["results"].size(), 1u) << r.out;
  EXPECT_EQ(j["results"][0]["label"], "ch\xef\xbf\xbdvre");
}

TEST_F(IndexCommand, RerunSkipsUnchangedFilesAndIdsAreRelativePaths) {
  ASSERT_EQ(run_reebdex(index_args()).exit_code, 0);
  ASSERT_EQ(run_reebdex(index_args()).exit_code, 0);
  const auto models = run_reebdex("models --db " + db_ + " --collection tosca");
  EXPECT_EQ(models.exit_code, 0);
  EXPECT_NE(models.out.find("sub:horse0.off\thorse"), std::string::npos) << models.out;
  EXPECT_NE(models.out.find("cat0.off\tcat"), std::string::npos);
  const auto collections = run_reebdex("collections --db " + db_);
  EXPECT_NE(collections.out.find("tosca\t9 models"), std::string::npos) << collections.out;
}

TEST_F(IndexCommand, FailuresAreSummarisedAndExitOne) {
  std::ofstream(dir_ / "meshes" / "broken.off") << "OFF\n3 1 0\n0 0 0\n";
  const auto r = run_reebdex(index_args() + " " + (dir_ / "missing.off").string());
  EXPECT_EQ(r.exit_code, 1);
  const auto collections = run_reebdex("collections --db " + db_);
  EXPECT_NE(collections.out.find("tosca\t9 models"), std::string::npos) << collections.out;
}

// Folders nested inside `top` until their path is longer than PATH_MAX (4096 bytes): opening the
// innermost fails with "File name too long" whoever the user is, root included. Made with
// mkdirat and openat, since no path that long can be passed to mkdir.
void make_folders_beyond_path_max(const fs::path& top) {
  fs::create_directory(top);
  const std::string name(200, 'd');
  int folder = ::open(top.c_str(), O_RDONLY | O_DIRECTORY);
  for (std::size_t length = top.string().size(); folder >= 0 && length <= 4096;
       length += name.size() + 1) {
    ASSERT_EQ(::mkdirat(folder, name.c_str(), 0755), 0);
    const int inner = ::openat(folder, name.c_str(), O_RDONLY | O_DIRECTORY);
    ::close(folder);
    folder = inner;
  }
  ASSERT_GE(folder, 0);
  ::close(folder);
}

// Issue 14, item 3: a folder that could not be opened ended the walk, so that the files after it
// in directory order were neither indexed nor reported, and the exit code was 0. Each entry that
// cannot be read is now a failure of its own, and every readable mesh is indexed. Here the
// entries that no user can read, root included: a folder whose path is longer than PATH_MAX
// (opened by path, as its meshes would be), a broken link and a FIFO with a mesh's name.
TEST_F(IndexCommand, UnreadableEntriesAreFailuresAndTheWalkGoesOn) {
  const fs::path meshes = dir_ / "meshes";
  make_folders_beyond_path_max(meshes / "deep");
  fs::create_symlink(dir_ / "nowhere.off", meshes / "gone.off");
  ASSERT_EQ(::mkfifo((meshes / "pipe.off").c_str(), 0644), 0);
  const auto r = run_reebdex_with_stderr(index_args());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("12 files: 9 indexed, 0 unchanged (skipped), 3 failed"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("io_error: 3"), std::string::npos) << r.err;
  const auto deep = r.err.find((meshes / "deep").string() + "/ddd");
  EXPECT_NE(deep, std::string::npos) << r.err;
  EXPECT_NE(r.err.find(": File name too long\n", deep), std::string::npos) << r.err;
  EXPECT_NE(r.err.find((meshes / "gone.off").string() + ": broken symbolic link"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find((meshes / "pipe.off").string() + ": not a regular file"), std::string::npos)
      << r.err;
  const auto collections = run_reebdex("collections --db " + db_);
  EXPECT_NE(collections.out.find("tosca\t9 models"), std::string::npos) << collections.out;
}

// The same for a folder and a file of mode 000: the case of the issue, which ended the walk. Root
// reads them anyway, so as root the command runs as nobody (setpriv, util-linux), the fixture's
// folder given to nobody; where root cannot change user, the test is skipped.
TEST_F(IndexCommand, FolderAndFileWithoutPermissionAreFailures) {
  std::string as_unprivileged_user;
  if (::geteuid() == 0) {
    as_unprivileged_user = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
    if (reebdex::testing::run_shell_line(as_unprivileged_user + "true 2>/dev/null").exit_code != 0)
      GTEST_SKIP() << "running as root, who reads files of mode 000, and setpriv cannot make this "
                      "process nobody";
    ASSERT_EQ(std::system(("chown -R 65534:65534 '" + dir_.string() + "'").c_str()), 0);
  }
  const fs::path meshes = dir_ / "meshes";
  fs::create_directory(meshes / "locked");
  fs::copy_file(kMeshes + "/cat3.off", meshes / "locked" / "cat3.off");
  fs::permissions(meshes / "locked", fs::perms::none);
  fs::copy_file(kMeshes + "/cat4.off", meshes / "secret.off");
  fs::permissions(meshes / "secret.off", fs::perms::none);
  const auto r = reebdex::testing::run_shell_line(as_unprivileged_user + REEBDEX_BINARY + " " +
                                                  index_args() + " 2>&1");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("11 files: 9 indexed, 0 unchanged (skipped), 2 failed"), std::string::npos)
      << r.out;
  EXPECT_NE(
      r.out.find((meshes / "locked").string() + ": cannot open the folder: Permission denied"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find((meshes / "secret.off").string() + ": Permission denied"), std::string::npos)
      << r.out;
  const auto collections = run_reebdex("collections --db " + db_);
  EXPECT_NE(collections.out.find("tosca\t9 models"), std::string::npos) << collections.out;
}

// A path given that cannot be looked at names the OS reason (a name longer than 255 bytes: a
// reason that holds for root too), not "no such file".
TEST_F(IndexCommand, AGivenPathThatCannotBeReadGivesTheOsReason) {
  const std::string too_long = (dir_ / (std::string(300, 'x') + ".off")).string();
  const auto r = run_reebdex_with_stderr("index --db " + db_ + " --collection tosca " + too_long);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("io_error: 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(too_long + ": File name too long"), std::string::npos) << r.err;
}

TEST_F(IndexCommand, ReindexRecomputesFromStoredMeshes) {
  ASSERT_EQ(run_reebdex(index_args()).exit_code, 0);
  fs::remove_all(dir_ / "meshes");  // reindex needs only the database
  EXPECT_EQ(run_reebdex("reindex --db " + db_).exit_code, 0);
  const auto r = run_reebdex("search --db " + db_ + " --collection tosca -k 1 --json " + kMeshes +
                             "/horse7.off");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(r.out)["results"][0]["label"], "horse");
}

TEST_F(IndexCommand, SearchInAMissingCollectionFails) {
  ASSERT_EQ(run_reebdex(index_args()).exit_code, 0);
  EXPECT_EQ(
      run_reebdex("search --db " + db_ + " --collection nope " + kMeshes + "/cat3.off").exit_code,
      1);
}

}  // namespace
