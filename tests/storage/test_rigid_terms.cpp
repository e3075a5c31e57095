// Each model's rigid terms in the index (storage/rigid_table.h, schema version 9), against real
// index files: written with every model and read back bit for bit into its chart set; a BLOB of
// the wrong length, a value that is not finite, a lost row or a changed version leave the model
// out as damaged, named, never served; terms of another version with a whole checksum load
// without the term; and an index of schema version 8 (its rigid_terms table
// taken out, its checksums and settings as version 8 wrote them) opens, ranks its models as
// models without the term, and a reindex gives them their terms.
#include <gtest/gtest.h>

#include <cmath>

#include "catalog/catalog.h"
#include "core/matching/rigid_distance.h"
#include "core/pipeline/analysis_chart_set.h"
#include "storage/model_check.h"
#include "storage/model_check_table.h"
#include "storage/schema_migrations.h"
#include "storage/settings_table.h"
#include "support/model_index_fixture.h"
#include "support/raw_sql.h"
#include "support/snapshot_equality.h"

namespace reebdex {
namespace {

using namespace testing;

class RigidTermsTest : public ModelIndexTest {
 protected:
  void store_all() {
    auto index = open_index();
    put_all(*index, "c");
  }
  // Runs `sql` on model `id`'s rigid_terms row, then opens the index and returns why the model
  // is damaged ("" when it is served).
  std::string damage_after(const std::string& id, const std::string& sql) {
    sql_run(path_,
            sql + " WHERE model_id = (SELECT id FROM models WHERE external_id = '" + id + "')");
    auto index = open_index();
    const auto c = index->snapshot()->find("c");
    EXPECT_EQ(c->models.size() + c->damaged.size(), samples().size());
    for (const DamagedModel& d : c->damaged)
      if (d.id == id) return d.reason;
    EXPECT_TRUE(c->models.position_of(id)) << id;
    return "";
  }
};

TEST_F(RigidTermsTest, EveryModelsTermsComeBackBitForBit) {
  store_all();
  EXPECT_EQ(sql_number(path_, "PRAGMA user_version"), latest_schema_version());
  EXPECT_EQ(sql_number(path_,
                       "SELECT count(*) FROM rigid_terms WHERE version = 1 AND "
                       "length(panorama) = 4 * 486 AND length(d2) = 4 * 64"),
            std::int64_t(samples().size()));
  auto index = open_index();
  const auto c = index->snapshot()->find("c");
  ASSERT_TRUE(c->damaged.empty()) << c->damaged[0].reason;
  for (const Sample& s : samples()) {
    const auto at = c->models.position_of(s.id);
    ASSERT_TRUE(at) << s.id;
    const ChartSet& loaded = c->models.charts(*at);
    ASSERT_EQ(loaded.rigid.size(), panorama_size()) << s.id;
    EXPECT_EQ(std::vector<float>(loaded.rigid.begin(), loaded.rigid.end()), s.analysis.rigid)
        << s.id;
    EXPECT_TRUE(
        std::equal(loaded.d2.begin(), loaded.d2.end(), s.analysis.d2.begin(), s.analysis.d2.end()))
        << s.id;
    EXPECT_TRUE(same_set(loaded, analysis_chart_set(s.analysis))) << s.id;
    EXPECT_EQ(rigid_distance(loaded.rigid, s.analysis.rigid), 0.0) << s.id;
  }
}

TEST_F(RigidTermsTest, AShortPanoramaIsDamage) {
  store_all();
  const std::string why =
      damage_after("cat0", "UPDATE rigid_terms SET panorama = substr(panorama, 1, 400)");
  EXPECT_NE(why.find("rigid terms"), std::string::npos) << why;
  EXPECT_NE(why.find("100 panorama values"), std::string::npos) << why;
}

TEST_F(RigidTermsTest, ABlobNotOfWholeFloatsIsDamage) {
  store_all();
  const std::string why = damage_after("dog0", "UPDATE rigid_terms SET d2 = substr(d2, 1, 255)");
  EXPECT_NE(why.find("rigid terms"), std::string::npos) << why;
  EXPECT_NE(why.find("255 bytes"), std::string::npos) << why;
}

TEST_F(RigidTermsTest, ANanIsDamage) {
  store_all();
  // 0x7fc00000, a quiet NaN, little-endian, in place of the first D2 bin.
  const std::string why =
      damage_after("horse0", "UPDATE rigid_terms SET d2 = X'0000C07F' || substr(d2, 5)");
  EXPECT_NE(why.find("not a finite"), std::string::npos) << why;
}

TEST_F(RigidTermsTest, ALostRowOrAnotherVersionDoesNotMatchTheChecksum) {
  store_all();
  EXPECT_NE(damage_after("sphere", "DELETE FROM rigid_terms").find("checksum"), std::string::npos);
  EXPECT_NE(damage_after("genus2", "UPDATE rigid_terms SET version = 2").find("checksum"),
            std::string::npos);
  // The others are served whole.
  EXPECT_EQ(damage_after("limbs2", "UPDATE rigid_terms SET version = version"), "");
}

// Terms of another descriptor version, their checksum whole (as a later reebdex would write them),
// load with the model but are not ranked with: not comparable with this version's queries.
TEST_F(RigidTermsTest, TermsOfAnotherVersionLoadWithoutTheTerm) {
  store_all();
  const Sample& s = sample("dog0");
  StoredRigidTerms later = stored_rigid_terms(s.analysis);
  later.version = kPanoramaVersion + 1;
  const std::int64_t collection = sql_number(path_, "SELECT id FROM collections");
  const std::string model = "(SELECT id FROM models WHERE external_id = 'dog0')";
  sql_run(path_, "UPDATE rigid_terms SET version = " + std::to_string(later.version) +
                     " WHERE model_id = " + model + "; UPDATE model_checks SET checksum = " +
                     std::to_string(std::int64_t(model_checksum(collection, s.id, s.label,
                                                                stored_charts(s.analysis.signature),
                                                                s.analysis.spectrum, later))) +
                     " WHERE model_id = " + model);
  auto index = open_index();
  const auto c = index->snapshot()->find("c");
  ASSERT_TRUE(c->damaged.empty()) << c->damaged[0].reason;
  const auto at = c->models.position_of("dog0");
  ASSERT_TRUE(at);
  EXPECT_TRUE(c->models.charts(*at).rigid.empty());
  EXPECT_TRUE(c->models.charts(*at).d2.empty());
  EXPECT_EQ(c->models.charts(*c->models.position_of("cat0")).rigid.size(), panorama_size());
}

TEST_F(RigidTermsTest, ASchema8IndexOpensRanksWithoutTheTermAndAReindexGivesIt) {
  store_all();
  // As version 8 left it: no rigid_terms table, checksums without the terms, ranking fused and
  // no rigid_weight row (the default of then), the settings' checksum made again.
  sql_run(path_,
          "DROP TABLE rigid_terms; DELETE FROM model_checks; DELETE FROM collection_settings "
          "WHERE key IN ('rigid_weight', '#checksum'); UPDATE collection_settings SET value = "
          "'fused' WHERE key = 'ranking'; PRAGMA user_version = 8");
  {
    Result<SqliteConnection> c = SqliteConnection::open(path_);
    ASSERT_TRUE(c) << c.error().message;
    ASSERT_TRUE(fill_model_checks(*c, RigidTermsTable::absent));
    ASSERT_TRUE(fill_settings_checksums(*c));
  }
  auto index = open_index();
  ASSERT_TRUE(index);
  const auto c = index->snapshot()->find("c");
  ASSERT_TRUE(c->damaged.empty()) << c->damaged[0].reason;
  ASSERT_EQ(c->models.size(), samples().size());
  for (std::size_t m = 0; m < c->models.size(); ++m) {
    EXPECT_TRUE(c->models.charts(m).rigid.empty());
    EXPECT_TRUE(c->models.charts(m).d2.empty());
  }
  EXPECT_EQ(setting_text(c->settings, "ranking"), "fused");
  EXPECT_EQ(setting_text(c->settings, "rigid_weight"), "0");

  Catalog catalog(*index, {}, {});
  const Sample& cat = sample("cat0");
  auto before = catalog.search("c", cat.bytes, cat.format, 3);
  ASSERT_TRUE(before) << before.error().message;
  EXPECT_EQ(before->query.rigid.size(), panorama_size());
  for (const RankedModel& r : before->ranked) EXPECT_EQ(r.rigid, kNoRigidDistance);

  auto report = catalog.reindex("c", {{"ranking", "rigid"}});
  ASSERT_TRUE(report) << report.error().message;
  const auto after_reindex = index->snapshot()->find("c");
  for (std::size_t m = 0; m < after_reindex->models.size(); ++m)
    EXPECT_EQ(after_reindex->models.charts(m).rigid.size(), panorama_size());
  auto after = catalog.search("c", cat.bytes, cat.format, 3);
  ASSERT_TRUE(after) << after.error().message;
  EXPECT_EQ(after->collection->models.id(after->ranked[0].index), "cat0");
  EXPECT_EQ(after->ranked[0].rigid, 0.0);
  EXPECT_EQ(after->ranked[0].distance, 0.0);
  EXPECT_GT(after->ranked[1].rigid, 0.0);
  EXPECT_LT(after->ranked[1].rigid, kNoRigidDistance);
  EXPECT_EQ(after->ranked[1].distance, after->ranked[1].rigid);
  index.reset();
  EXPECT_EQ(sql_number(path_, "PRAGMA user_version"), latest_schema_version());
  EXPECT_EQ(sql_number(path_, "SELECT count(*) FROM rigid_terms"), std::int64_t(samples().size()));
}

}  // namespace
}  // namespace reebdex
