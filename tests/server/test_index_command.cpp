// Bulk indexing and search from the command line, on a real SQLite file and real meshes:
// held-back poses find their class first, re-running skips unchanged files, failures are
// summarised with a non-zero exit, and reindex recomputes everything from the stored meshes.
#include <gtest/gtest.h>
#include <unistd.h>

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
  void TearDown() override { fs::remove_all(dir_); }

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
  }
  // The table gives the distance and its two parts, the spectral one a number.
  const auto table =
      run_reebdex("search --db " + db_ + " --collection tosca -k 1 " + kMeshes + "/cat3.off");
  ASSERT_EQ(table.exit_code, 0);
  EXPECT_NE(table.out.find("| rank | id | label | distance | rcu | spectral |"), std::string::npos)
      << table.out;
  EXPECT_EQ(table.out.find(" - |"), std::string::npos) << table.out;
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
  EXPECT_NE(models.out.find("sub/horse0.off\thorse"), std::string::npos) << models.out;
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
