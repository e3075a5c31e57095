// The charts companion (storage/chart_companion.h) on real index files: a start after it was
// written reads it and holds exactly what a start from the rows holds (chart sets to the bit,
// payloads, damaged models); any write to a table the load reads, by reebdex or by the sqlite3
// shell, changes the index's generation so the companion is not read; a damaged or foreign
// companion is refused and the rows read instead; nothing is written when nothing changed or
// once the daemon stops.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <zlib.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "storage/chart_companion.h"
#include "storage/model_index.h"
#include "storage/model_payload.h"
#include "support/http_testing.h"
#include "support/model_index_fixture.h"
#include "support/raw_sql.h"
#include "support/snapshot_equality.h"

namespace reebdex {
namespace {

using namespace testing;
namespace fs = std::filesystem;

class ChartCompanionTest : public ModelIndexTest {
 protected:
  // Two collections, payloads on two models, one model damaged in its rows.
  void store() {
    auto index = open_index();
    put_all(*index, "first");
    ASSERT_TRUE(index->create_collection("second"));
    ASSERT_TRUE(index->put_model("second", to_store(sample("horse0"), "h", "other"), false));
    for (const char* id : {"cat0", "limbs2"})
      ASSERT_TRUE(index->set_payload("first", id,
                                     *parse_payload(std::string("{\"shelf\":\"") + id + "\"}")));
    index.reset();
    sql_run(path_,
            "UPDATE charts SET area_ratio = area_ratio * 0.5 WHERE model_id IN "
            "(SELECT id FROM models WHERE external_id = 'dog0')");
  }
  std::size_t write_companion(ModelIndex& index) {
    std::atomic<bool> stop{false};
    Result<std::size_t> written = index.write_companion(stop);
    EXPECT_TRUE(written) << written.error().code << ": " << written.error().message;
    return written ? *written : 0;
  }
  std::string companion() const { return chart_companion_path(path_); }
  static std::map<std::string, std::string> payloads(const CollectionSnapshot& c) {
    std::map<std::string, std::string> out;
    for (std::size_t m = 0; m < c.models.size(); ++m)
      if (c.models.payload(m)) out[c.models.id(m)] = c.models.payload(m)->json;
    return out;
  }
  static void expect_same(const IndexSnapshot& a, const IndexSnapshot& b) {
    expect_same_snapshot(a, b);
    for (std::size_t c = 0; c < a.collections.size() && c < b.collections.size(); ++c) {
      EXPECT_EQ(payloads(*a.collections[c]), payloads(*b.collections[c]));
      ASSERT_EQ(a.collections[c]->damaged.size(), b.collections[c]->damaged.size());
      for (std::size_t d = 0; d < a.collections[c]->damaged.size(); ++d) {
        EXPECT_EQ(a.collections[c]->damaged[d].id, b.collections[c]->damaged[d].id);
        EXPECT_EQ(a.collections[c]->damaged[d].reason, b.collections[c]->damaged[d].reason);
      }
    }
  }
};

TEST_F(ChartCompanionTest, AStartAfterItWasWrittenReadsItAndHoldsWhatTheRowsGive) {
  store();
  std::shared_ptr<const IndexSnapshot> from_rows;
  {
    auto index = open_index();
    EXPECT_FALSE(index->loaded_from_companion());
    EXPECT_NE(index->companion_refused().find("there is none"), std::string::npos)
        << index->companion_refused();
    from_rows = index->snapshot();
    ASSERT_EQ(from_rows->find("first")->damaged.size(), 1u);
    const std::size_t written = write_companion(*index);
    EXPECT_EQ(written, fs::file_size(companion()));
    EXPECT_FALSE(fs::exists(companion() + ".writing"));
  }
  auto index = open_index();
  EXPECT_TRUE(index->loaded_from_companion()) << index->companion_refused();
  expect_same(*from_rows, *index->snapshot());
  EXPECT_EQ(payloads(*index->snapshot()->find("first")).size(), 2u);
  // Already current: nothing to write again.
  EXPECT_EQ(write_companion(*index), 0u);
}

// A companion written from a snapshot that writes made (a put, a payload, a delete) holds what a
// start from the rows holds; a write after it makes the next start read the rows.
TEST_F(ChartCompanionTest, WrittenAfterWritesItHoldsTheRowsAndAWriteAfterItIsNotMissed) {
  store();
  {
    auto index = open_index();
    write_companion(*index);
  }
  {
    auto index = open_index();
    ASSERT_TRUE(index->loaded_from_companion());
    ASSERT_TRUE(index->put_model("second", to_store(sample("cat0"), "c", "cat"), false));
    ASSERT_TRUE(index->set_payload("second", "h", *parse_payload("{\"shelf\": 3}")));
    ASSERT_TRUE(index->delete_model("first", "limbs0"));
    // The companion it read is not what is served now: written again, from the snapshot.
    EXPECT_GT(write_companion(*index), 0u);
  }
  IndexOpenOptions from_rows;
  from_rows.no_companion = true;
  auto rows = ModelIndex::open(path_, from_rows);
  ASSERT_TRUE(rows);
  EXPECT_FALSE((*rows)->loaded_from_companion());
  const std::shared_ptr<const IndexSnapshot> expected = (*rows)->snapshot();
  rows->reset();
  {
    auto index = open_index();
    EXPECT_TRUE(index->loaded_from_companion()) << index->companion_refused();
    expect_same(*expected, *index->snapshot());
    ASSERT_TRUE(index->delete_model("second", "c"));
  }
  auto index = open_index();
  EXPECT_FALSE(index->loaded_from_companion());
  EXPECT_NE(index->companion_refused().find("another generation"), std::string::npos)
      << index->companion_refused();
  EXPECT_FALSE(index->snapshot()->find("second")->models.position_of("c").has_value());
  EXPECT_FALSE(fs::exists(companion())) << "a stale companion is removed at the opening";
}

// Every table the load reads, changed from outside reebdex: even an update that leaves the row as
// it was changes the generation.
TEST_F(ChartCompanionTest, AnyChangeToATableTheLoadReadsChangesTheGeneration) {
  store();
  for (const char* change : {
           "UPDATE collections SET name = name",
           "UPDATE collection_settings SET value = value",
           "UPDATE models SET label = label",
           "UPDATE charts SET area_ratio = area_ratio WHERE chart_index = 0",
           "UPDATE spectra SET eigenvalues = eigenvalues",
           "UPDATE model_checks SET checksum = checksum",
           "UPDATE payloads SET payload = payload",
           "UPDATE rigid_terms SET version = version",
           "DELETE FROM payloads",
           "INSERT INTO collections (name, created_at, uid) VALUES ('x', '', 'u')",
       }) {
    const std::int64_t before = sql_number(path_, "SELECT value FROM index_generation");
    sql_run(path_, change);
    EXPECT_NE(sql_number(path_, "SELECT value FROM index_generation"), before) << change;
  }
  const std::int64_t before = sql_number(path_, "SELECT value FROM index_generation");
  sql_run(path_, "SELECT COUNT(*) FROM models; UPDATE thumbnails SET png = png");
  EXPECT_EQ(sql_number(path_, "SELECT value FROM index_generation"), before)
      << "reads and thumbnails (which no load reads) leave it";
}

TEST_F(ChartCompanionTest, AChangeByTheSqliteShellMakesTheNextStartReadTheRows) {
  store();
  {
    auto index = open_index();
    write_companion(*index);
  }
  // A label is under its model's checksum: read from the rows, cat0 is damaged now, where the
  // companion would have served it as it was.
  sql_run(path_, "UPDATE models SET label = 'renamed' WHERE external_id = 'cat0'");
  auto index = open_index();
  EXPECT_FALSE(index->loaded_from_companion());
  const auto first = index->snapshot()->find("first");
  EXPECT_FALSE(first->models.position_of("cat0").has_value());
  ASSERT_EQ(first->damaged.size(), 2u);
  EXPECT_EQ(first->damaged[0].id, "cat0");
}

TEST_F(ChartCompanionTest, ADamagedCompanionIsRefusedAndTheRowsRead) {
  store();
  std::shared_ptr<const IndexSnapshot> from_rows;
  {
    auto index = open_index();
    from_rows = index->snapshot();
    write_companion(*index);
  }
  const std::string whole = read_file(companion());
  for (std::size_t at : {std::size_t(9), std::size_t(30), whole.size() / 2, whole.size() - 3}) {
    std::string damaged = whole;
    damaged[at] = char(damaged[at] ^ 0x20);
    std::ofstream(companion(), std::ios::binary | std::ios::trunc) << damaged;
    auto index = open_index();
    EXPECT_FALSE(index->loaded_from_companion()) << "byte " << at;
    EXPECT_FALSE(index->companion_refused().empty()) << "byte " << at;
    expect_same(*from_rows, *index->snapshot());
  }
  std::ofstream(companion(), std::ios::binary | std::ios::trunc)
      << whole.substr(0, whole.size() / 3);
  auto index = open_index();
  EXPECT_FALSE(index->loaded_from_companion());
  expect_same(*from_rows, *index->snapshot());
}

// Counts are believed only as far as the bytes can frame them: a header whose CRC-32 holds but
// that claims 2^40 models is refused (a reserve of them would have failed the opening itself).
TEST_F(ChartCompanionTest, AHeaderClaimingMoreModelsThanItsBytesIsRefused) {
  store();
  {
    auto index = open_index();
    write_companion(*index);
  }
  std::string bytes = read_file(companion());
  std::uint32_t header = 0, length = 0, uid = 0;
  std::memcpy(&header, bytes.data() + 12, 4);
  const std::size_t at = 12 + 8 + header;  // the first collection's framed header
  std::memcpy(&length, bytes.data() + at, 4);
  std::memcpy(&uid, bytes.data() + at + 8, 4);
  const std::uint64_t claimed = std::uint64_t(1) << 40;
  std::memcpy(bytes.data() + at + 8 + 4 + uid + 8, &claimed, 8);
  const auto crc = std::uint32_t(
      crc32_z(0, reinterpret_cast<const Bytef*>(bytes.data() + at + 8), length));
  std::memcpy(bytes.data() + at + 4, &crc, 4);
  std::ofstream(companion(), std::ios::binary | std::ios::trunc) << bytes;
  auto index = open_index();
  ASSERT_TRUE(index);
  EXPECT_FALSE(index->loaded_from_companion());
  EXPECT_NE(index->companion_refused().find("damaged collection header"), std::string::npos)
      << index->companion_refused();
  EXPECT_EQ(index->snapshot()->find("first")->models.size(), samples().size() - 1);
}

// A FIFO where the companion would be is not opened (that would wait forever), and the companion
// is made with the index file's mode: it holds every id, label and payload.
TEST_F(ChartCompanionTest, AFifoIsNotOpenedAndTheCompanionHasTheIndexsMode) {
  store();
  ASSERT_EQ(mkfifo(companion().c_str(), 0600), 0);
  fs::permissions(path_, fs::perms::owner_read | fs::perms::owner_write);
  auto index = open_index();
  ASSERT_TRUE(index);
  EXPECT_FALSE(index->loaded_from_companion());
  EXPECT_NE(index->companion_refused().find("not a companion"), std::string::npos)
      << index->companion_refused();
  EXPECT_GT(write_companion(*index), 0u);
  EXPECT_TRUE(fs::is_regular_file(companion()));
  EXPECT_EQ(fs::status(companion()).permissions(),
            fs::perms::owner_read | fs::perms::owner_write);
}

TEST_F(ChartCompanionTest, AnotherIndexsCompanionIsNotRead) {
  store();
  {
    auto index = open_index();
    write_companion(*index);
  }
  const std::string other = file_for("other");
  {
    auto index = open_index(other);
    put_all(*index, "first");
  }
  fs::copy_file(companion(), chart_companion_path(other));
  auto index = open_index(other);
  EXPECT_FALSE(index->loaded_from_companion());
  EXPECT_EQ(index->snapshot()->find("first")->damaged.size(), 0u);
  EXPECT_EQ(index->snapshot()->collections.size(), 1u);
}

TEST_F(ChartCompanionTest, AStopLeavesNoFile) {
  store();
  auto index = open_index();
  std::atomic<bool> stop{true};
  Result<std::size_t> written = index->write_companion(stop);
  ASSERT_FALSE(written);
  EXPECT_EQ(written.error().code, "cancelled");
  EXPECT_FALSE(fs::exists(companion()));
  EXPECT_FALSE(fs::exists(companion() + ".writing"));
}

TEST(ChartCompanionPath, IsBesideTheIndexAndNoneForAnIndexInMemory) {
  EXPECT_EQ(chart_companion_path("/srv/shapes/index.db"), "/srv/shapes/index.db.reebdex-charts");
  EXPECT_EQ(chart_companion_path("index.db"), "index.db.reebdex-charts");
  EXPECT_EQ(chart_companion_path(":memory:"), "");
  EXPECT_EQ(chart_companion_path(""), "");
}

}  // namespace
}  // namespace reebdex
