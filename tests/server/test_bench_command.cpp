// `reebdex bench` over a folder, as the realworld timing benchmark runs it: every mesh that is
// accepted gets its row, a refused one is listed with its error code instead of stopping the
// run, and the totals are summarised (median, p95, the slowest). And `reebdex bench-open`, whose
// index of N copies must open whole, with every copy in the snapshot. And `reebdex bench-fill`,
// whose collection gets the settings its copies are analysed with, and which writes into an
// existing collection only if it has them, and whose --buckets spread the copies over labels and
// payloads that a filter keeps 1/N of.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "catalog/search_scope.h"
#include "storage/model_index.h"
#include "support/command_run.h"
#include "support/raw_sql.h"

namespace {

namespace fs = std::filesystem;

const std::string kTosca = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes";

TEST(BenchCommand, AFolderIsTimedPastARefusedMeshAndSummarised) {
  const fs::path dir = fs::path(::testing::TempDir()) / "bench_folder";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(kTosca + "/cat0.off", dir / "a_cat.off");
  fs::copy_file(kTosca + "/horse0.off", dir / "c_horse.off");
  std::ofstream(dir / "b_empty.obj") << "# no vertices, no faces\n";

  const auto r = reebdex::testing::run_reebdex("bench --runs 1 " + dir.string());
  // Exit 3: some mesh was refused, the others were timed.
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.out.find("| a_cat.off | 5000 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| c_horse.off |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("refused: b_empty.obj: mesh_empty"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 meshes timed, 1 refused: total per mesh median"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("slowest 1: "), std::string::npos) << r.out;
}

TEST(BenchCommand, FilesKeepTheOrderGivenForTheGrowthExponent) {
  const auto r = reebdex::testing::run_reebdex("bench --runs 1 " + kTosca + "/horse0.off " +
                                               kTosca + "/cat0.off");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(r.out.find("| horse0.off |"), r.out.find("| cat0.off |")) << r.out;
  EXPECT_NE(r.out.find("growth exponent 1->2"), std::string::npos) << r.out;
}

TEST(BenchCommand, OpeningBenchmarkMakesAWholeIndexOfNModels) {
  const fs::path db = fs::path(::testing::TempDir()) / "bench-open-test.db";
  for (const char* suffix : {"", "-wal"}) fs::remove(db.string() + suffix);
  const auto r = reebdex::testing::run_reebdex("bench-open " + kTosca + "/cat0.off --db " +
                                               db.string() + " --models 25 --runs 1");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("| 25 | "), std::string::npos) << "all 25 copies loaded, none damaged\n"
                                                      << r.out;
  // A second run reuses the file.
  EXPECT_EQ(reebdex::testing::run_reebdex("bench-open " + kTosca + "/cat0.off --db " + db.string() +
                                          " --models 25 --runs 1")
                .exit_code,
            0);
  fs::remove(db);
}

// The review's bench-fill created the collection with the defaults, analysed with the flags, and
// wrote into a collection of other settings without a word.
TEST(BenchCommand, FillMakesItsCollectionWithItsSettingsAndRefusesOtherSettings) {
  const fs::path db = fs::path(::testing::TempDir()) / "bench-fill-settings.db";
  for (const char* suffix : {"", "-wal"}) fs::remove(db.string() + suffix);
  const std::string fill = "bench-fill " + kTosca + "/cat0.off --db " + db.string() +
                           " --collection c --models 2 --persistence ";
  const auto first = reebdex::testing::run_reebdex(fill + "0.1");
  ASSERT_EQ(first.exit_code, 0) << first.out;
  EXPECT_EQ(reebdex::testing::sql_number(db.string(),
                                         "SELECT CAST(value * 1000 AS INTEGER) FROM "
                                         "collection_settings WHERE key = 'persistence'"),
            100);
  const auto refused = reebdex::testing::run_reebdex_with_stderr(fill + "0.2");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("settings_differ"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("persistence = 0.1"), std::string::npos) << refused.err;
  EXPECT_EQ(reebdex::testing::run_reebdex(fill + "0.1").exit_code, 0) << "the same settings";
  fs::remove(db);
}

// Both ways of filling (copies by SQL, and each model stored) give copy i the label copy-b and
// the payload {"bucket": b, "copy": i}, b = i mod N, and the index loads them whole (a copy's
// checksum covers its new label).
TEST(BenchCommand, FillBucketsKeepOneNthOfTheCopiesByLabelAndByPayload) {
  for (const std::string way : {" --copies-by-sql", ""}) {
    const fs::path db = fs::path(::testing::TempDir()) / "bench-fill-buckets.db";
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db.string() + suffix);
    const auto fill = reebdex::testing::run_reebdex(
        "bench-fill " + kTosca + "/cat0.off " + kTosca + "/dog0.off --db " + db.string() +
        " --collection c --models 202 --buckets 10" + way);
    ASSERT_EQ(fill.exit_code, 0) << fill.out;
    auto index = reebdex::ModelIndex::open(db.string());
    ASSERT_TRUE(index) << index.error().message;
    const auto c = (*index)->snapshot()->find("c");
    ASSERT_TRUE(c);
    EXPECT_EQ(c->models.size(), 202u) << way;
    EXPECT_EQ(c->damage_count(), 0) << way;
    reebdex::SearchScope by_label, by_payload;
    by_label.labels = {"copy-3"};
    by_payload.filters = {{"bucket", "3"}};
    const auto labelled = reebdex::admitted_models(c->models, by_label);
    EXPECT_EQ(labelled, reebdex::admitted_models(c->models, by_payload)) << way;
    // By SQL: copies 1..100 of each source (its first model keeps "copy"); else models 0..201.
    EXPECT_EQ(std::count(labelled.begin(), labelled.end(), 1), 20) << way;
    for (std::size_t i = 0; i < c->models.size(); ++i)
      if (labelled[i]) {
        const std::string text = c->models.payload(i)->json;
        EXPECT_NE(text.find("\"bucket\":3,\"copy\":"), std::string::npos) << text;
      }
    index->reset();
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db.string() + suffix);
  }
}

}  // namespace
