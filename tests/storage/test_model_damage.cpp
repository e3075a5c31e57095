// A damaged file is never served as if whole (storage/model_check.h), against real index files:
// random bytes written over a page of the charts table, for a sweep of seeds, leave every
// damaged model detected (left out, named with a reason) or the file refused, and every model
// served exactly as written; values that no analysis gives (a NaN sample, a negative area) are
// left out even with a checksum made to match; a lost model row is counted; and a damaged model
// comes back whole when it is written again, and goes when it is deleted. A stale page of the
// models' unique index (written back as it was before a model was added) is mended at opening
// (rebuilt from the table), refused by a read-only opening and by a restore, and refused when the
// table holds two rows of one id that the stale index let in.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "core/matching/ranking.h"
#include "core/pipeline/analysis_chart_set.h"
#include "storage/chart_blob.h"
#include "storage/index_restore.h"
#include "storage/model_check.h"
#include "storage/model_index.h"
#include "support/model_index_fixture.h"
#include "support/raw_sql.h"
#include "support/snapshot_equality.h"

namespace reebdex {
namespace {

using namespace testing;
namespace fs = std::filesystem;

std::string hex(const std::string& bytes) {
  static const char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char b : bytes) {
    out += kHex[b >> 4];
    out += kHex[b & 15];
  }
  return out;
}

class ModelDamageTest : public ModelIndexTest {
 protected:
  // Rewrites the stored chart `chart` of model `id` as `change` makes it, with its checksum
  // recomputed to match: only the value checks can catch it then.
  template <class Change>
  void tamper(const std::string& id, int chart, Change&& change) {
    const Sample& s = sample(id);
    std::vector<StoredChart> charts = stored_charts(s.analysis.signature);
    change(charts[std::size_t(chart)]);
    const StoredChart& c = charts[std::size_t(chart)];
    const std::int64_t collection = sql_number(path_, "SELECT id FROM collections");
    const std::string model = "(SELECT id FROM models WHERE external_id = '" + id + "')";
    std::ostringstream sql;
    sql.precision(17);
    sql << "UPDATE charts SET area_ratio = " << c.area_ratio << ", samples = X'"
        << hex(encode_chart_samples(c.samples)) << "' WHERE chart_index = " << chart
        << " AND model_id = " << model << "; UPDATE model_checks SET checksum = "
        << std::int64_t(model_checksum(collection, id, s.label, charts, s.analysis.spectrum,
                                       stored_rigid_terms(s.analysis)))
        << " WHERE model_id = " << model;
    sql_run(path_, sql.str());
  }

  void store_all() {
    auto index = open_index();
    put_all(*index, "c");
  }

  // Every sample in "c", then "extra" added, and the unique index's one page written back as it
  // was before: the table has "extra", its index does not (a stale page, as a lost write leaves).
  void store_with_stale_unique_index() {
    store_all();
    const std::string index = "sqlite_autoindex_models_1";
    ASSERT_EQ(sql_number(path_, "SELECT count(*) FROM dbstat WHERE name = '" + index + "'"), 1);
    const std::int64_t page_size = sql_number(path_, "PRAGMA page_size");
    const std::int64_t page =
        sql_number(path_, "SELECT rootpage FROM sqlite_schema WHERE name = '" + index + "'");
    std::string old(std::size_t(page_size), '\0');
    {
      std::ifstream file(path_, std::ios::binary);
      file.seekg((page - 1) * page_size);
      file.read(old.data(), page_size);
    }
    {
      auto opened = open_index();
      ASSERT_TRUE(opened->put_model("c", to_store(sample("cat0"), "extra", "x"), false));
    }
    ASSERT_FALSE(fs::exists(path_ + "-wal"));
    std::fstream file(path_, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp((page - 1) * page_size);
    file.write(old.data(), page_size);
  }

  std::int64_t rows_of(const std::string& id) {
    return sql_number(path_,
                      "SELECT count(*) FROM models NOT INDEXED WHERE external_id = '" + id + "'");
  }
};

// The review found 39 of 40 such damages served; now each one is detected or refused.
TEST_F(ModelDamageTest, RandomPageDamageIsDetectedOrRefusedNeverServed) {
  store_all();
  const auto whole = open_index()->snapshot()->find("c");
  ASSERT_EQ(whole->models.size(), samples().size());
  const std::int64_t page_size = sql_number(path_, "PRAGMA page_size");
  std::vector<std::int64_t> pages;
  for (std::int64_t page = 1;; ++page) {
    const std::int64_t p = sql_number(path_,
                                      "SELECT pageno FROM dbstat WHERE name = 'charts' "
                                      "ORDER BY pageno LIMIT 1 OFFSET " +
                                          std::to_string(page - 1));
    if (p < 0) break;
    pages.push_back(p);
  }
  ASSERT_GT(pages.size(), 3u);
  const std::string damaged_path = file_for("damaged");
  int refused = 0, detected = 0, unharmed = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    remove_files(damaged_path);
    fs::copy_file(path_, damaged_path);
    std::mt19937 random(seed);
    const std::int64_t page = pages[random() % pages.size()];
    const std::int64_t at = (page - 1) * page_size + std::int64_t(random() % (page_size - 512));
    std::string junk(512, '\0');
    for (char& b : junk) b = char(random() & 0xff);
    {
      std::fstream file(damaged_path, std::ios::in | std::ios::out | std::ios::binary);
      file.seekp(at);
      file.write(junk.data(), std::streamsize(junk.size()));
    }
    Result<std::unique_ptr<ModelIndex>> index = ModelIndex::open(damaged_path);
    if (!index) {
      ++refused;
      EXPECT_EQ(index.error().code, "storage_corrupt") << seed << ": " << index.error().message;
      continue;
    }
    const auto c = (*index)->snapshot()->find("c");
    ASSERT_NE(c, nullptr) << seed;
    // Every model is served exactly as written, or named as damaged.
    EXPECT_EQ(std::int64_t(c->models.size()) + c->damage_count(),
              std::int64_t(whole->models.size()))
        << seed;
    for (std::size_t m = 0; m < c->models.size(); ++m) {
      const auto at_whole = whole->models.position_of(c->models.id(m));
      ASSERT_TRUE(at_whole) << seed << ": " << c->models.id(m);
      const std::size_t w = *at_whole;
      EXPECT_TRUE(same_set(c->models.charts(m), whole->models.charts(w)))
          << seed << ": " << c->models.id(m);
      EXPECT_EQ(c->models.label(m), whole->models.label(w));
    }
    (c->damage_count() > 0 ? detected : unharmed)++;
  }
  std::printf("40 damaged files: %d refused, %d with damaged models left out, %d unharmed\n",
              refused, detected, unharmed);
  EXPECT_GT(refused + detected, 20) << "the sweep hardly damaged anything";
}

TEST_F(ModelDamageTest, ANanSampleWithAMatchingChecksumIsLeftOut) {
  store_all();
  tamper("cat0", 2, [](StoredChart& c) { c.samples[5] = std::numeric_limits<float>::quiet_NaN(); });
  auto index = open_index();
  const auto c = index->snapshot()->find("c");
  ASSERT_EQ(c->damaged.size(), 1u);
  EXPECT_EQ(c->damaged[0].id, "cat0");
  EXPECT_NE(c->damaged[0].reason.find("sample"), std::string::npos) << c->damaged[0].reason;
  EXPECT_EQ(int(c->models.position_of("cat0").has_value()), 0);
  // No answer holds a distance that is not a number.
  for (const Sample& query : samples())
    for (const RankedModel& r :
         rank_models(analysis_chart_set(query.analysis), c->models.chart_sets(), 20))
      EXPECT_TRUE(std::isfinite(r.distance)) << query.id;
}

TEST_F(ModelDamageTest, ANegativeAreaWithAMatchingChecksumIsLeftOut) {
  store_all();
  tamper("dog0", 0, [](StoredChart& c) { c.area_ratio = -6e30; });
  auto index = open_index();
  const auto c = index->snapshot()->find("c");
  ASSERT_EQ(c->damaged.size(), 1u);
  EXPECT_EQ(c->damaged[0].id, "dog0");
  EXPECT_NE(c->damaged[0].reason.find("area"), std::string::npos) << c->damaged[0].reason;
}

TEST_F(ModelDamageTest, ChangedValuesAndMissingChecksumsAreDetected) {
  store_all();
  sql_run(path_,
          "UPDATE charts SET f_span_ratio = f_span_ratio * 0.99 WHERE chart_index = 1 AND "
          "model_id = (SELECT id FROM models WHERE external_id = 'horse0');"
          "UPDATE models SET label = 'cow' WHERE external_id = 'dog0';"
          "DELETE FROM model_checks WHERE model_id = "
          "(SELECT id FROM models WHERE external_id = 'sphere')");
  auto index = open_index();
  const auto c = index->snapshot()->find("c");
  std::map<std::string, std::string> damaged;
  for (const DamagedModel& d : c->damaged) damaged[d.id] = d.reason;
  ASSERT_EQ(damaged.size(), 3u);
  EXPECT_NE(damaged["horse0"].find("checksum"), std::string::npos);
  EXPECT_NE(damaged["dog0"].find("checksum"), std::string::npos);
  EXPECT_NE(damaged["sphere"].find("checksum is missing"), std::string::npos);
  EXPECT_EQ(c->models.size(), samples().size() - 3);
}

// A models page that loses a row loses the model's id too: it is counted, against its collection.
TEST_F(ModelDamageTest, ALostModelRowIsCounted) {
  store_all();
  sql_run(path_, "PRAGMA foreign_keys = OFF; DELETE FROM models WHERE external_id = 'limbs2'");
  auto index = open_index();
  const auto c = index->snapshot()->find("c");
  EXPECT_EQ(c->lost_models, 1);
  EXPECT_EQ(c->damage_count(), 1);
  EXPECT_EQ(c->models.size(), samples().size() - 1);
}

TEST_F(ModelDamageTest, ADamagedModelComesBackWhenWrittenAgainAndGoesWhenDeleted) {
  store_all();
  sql_run(path_,
          "UPDATE charts SET area_ratio = area_ratio * 0.5 WHERE model_id IN "
          "(SELECT id FROM models WHERE external_id IN ('cat0', 'genus2'))");
  auto index = open_index();
  ASSERT_EQ(index->snapshot()->find("c")->damage_count(), 2);
  ASSERT_TRUE(index->put_model("c", to_store(sample("cat0")), true));
  ASSERT_TRUE(index->delete_model("c", "genus2"));
  const auto c = index->snapshot()->find("c");
  EXPECT_EQ(c->damage_count(), 0);
  EXPECT_EQ(int(c->models.position_of("cat0").has_value()), 1);
  index.reset();
  auto reopened = open_index();
  EXPECT_EQ(reopened->snapshot()->find("c")->damage_count(), 0);
  EXPECT_EQ(reopened->snapshot()->find("c")->models.size(), samples().size() - 1);
}

// The review's stale index page: "extra" vanished from listing and GET while the count had it,
// and a PUT of it made a second row. The opening finds the index out of step and rebuilds it.
TEST_F(ModelDamageTest, AStaleUniqueIndexPageIsRebuiltAtOpening) {
  store_with_stale_unique_index();
  auto index = open_index();
  ASSERT_NE(index, nullptr);
  EXPECT_NE(index->mended().find("sqlite_autoindex_models_1 of models is out of step"),
            std::string::npos)
      << index->mended();
  EXPECT_NE(index->mended().find("rebuilt from the table"), std::string::npos);
  EXPECT_TRUE(index->snapshot()->find("c")->models.position_of("extra"));
  EXPECT_TRUE(index->model("c", "extra"));
  ASSERT_TRUE(index->put_model("c", to_store(sample("cat0"), "extra", "y"), true));
  index.reset();
  EXPECT_EQ(rows_of("extra"), 1);
  EXPECT_EQ(sql_number(path_, "PRAGMA integrity_check"), 0) << "\"ok\" reads as the number 0";
  EXPECT_TRUE(open_index()->mended().empty());
}

TEST_F(ModelDamageTest, AStaleUniqueIndexPageIsRefusedReadOnlyAndByARestore) {
  store_with_stale_unique_index();
  IndexOpenOptions read_only;
  read_only.read_only = true;
  auto opened = ModelIndex::open(path_, read_only);
  ASSERT_FALSE(opened) << "served with a model missing from its index";
  EXPECT_EQ(opened.error().code, "storage_corrupt");
  EXPECT_NE(opened.error().message.find("out of step"), std::string::npos);
  const std::string target = file_for("restored");
  made_.push_back(target);
  auto restored = restore_index(path_, target);
  ASSERT_FALSE(restored) << "a snapshot that is no whole index was restored";
  EXPECT_EQ(restored.error().code, "snapshot_damaged");
  EXPECT_NE(restored.error().message.find("integrity_check"), std::string::npos)
      << restored.error().message;
  EXPECT_FALSE(fs::exists(target));
}

// What the stale index let in: a second row of "extra". Rebuilding the index cannot hold both:
// the file is refused, and left as it was.
TEST_F(ModelDamageTest, TwoRowsOfOneIdLetInByAStaleIndexAreRefused) {
  store_with_stale_unique_index();
  sql_run(path_,
          "INSERT INTO models (collection_id, external_id, label, vertices, faces, genus, "
          "surface_area, content_hash, signature_version, mesh_format, mesh_size, created_at, "
          "mesh) SELECT collection_id, external_id, 'twin', vertices, faces, genus, "
          "surface_area, content_hash, signature_version, mesh_format, mesh_size, created_at, "
          "mesh FROM models NOT INDEXED WHERE external_id = 'extra'");
  ASSERT_EQ(rows_of("extra"), 2);
  auto opened = ModelIndex::open(path_);
  ASSERT_FALSE(opened);
  EXPECT_EQ(opened.error().code, "storage_corrupt");
  EXPECT_NE(opened.error().message.find("rebuilding it failed"), std::string::npos)
      << opened.error().message;
  EXPECT_NE(opened.error().message.find("more than one row of c/extra (rows "), std::string::npos)
      << opened.error().message;
  EXPECT_EQ(rows_of("extra"), 2);
}

// A stored mesh is checked against its content hash when read: another model's BLOB in its place
// (zlib finds nothing wrong with it) is named as damage, not served as this model's bytes.
TEST_F(ModelDamageTest, AnotherModelsMeshInItsPlaceIsNamedNotServed) {
  store_all();
  sql_run(path_,
          "UPDATE models SET mesh = (SELECT mesh FROM models WHERE external_id = 'genus2'), "
          "mesh_size = (SELECT mesh_size FROM models WHERE external_id = 'genus2') "
          "WHERE external_id = 'cat0'");
  auto index = open_index();
  auto mesh = index->mesh("c", "cat0");
  ASSERT_FALSE(mesh) << "another model's bytes served as cat0's";
  EXPECT_EQ(mesh.error().code, "model_damaged");
  EXPECT_NE(mesh.error().message.find("model cat0 of c"), std::string::npos);
  EXPECT_NE(mesh.error().message.find("content hash"), std::string::npos);
  EXPECT_TRUE(index->mesh("c", "genus2"));
}

}  // namespace
}  // namespace reebdex
