// Migration 2 on an index file as version 1 wrote it (schema 1, rows written by the same
// statements version 1 used): every collection gets every setting with version 1's defaults
// and its models' oldest signature version, generation 1; models, charts and meshes are kept;
// the migrated index searches and reindexes. And settings written by this version survive a
// reopen exactly, a setting added later reads as the index was built, and a damaged settings
// row is refused at open.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <limits>

#include "catalog/catalog.h"
#include "core/matching/spectral_distance.h"
#include "storage/chart_table.h"
#include "storage/model_table.h"
#include "storage/prepared_model.h"
#include "storage/schema_migrations.h"
#include "storage/settings_table.h"
#include "support/http_testing.h"

namespace reebdex {
namespace {

using testing::tosca_mesh;

// Chart rows as version 1 wrote them: its columns, no Reeb graph nodes (version 7's).
void insert_version_1_charts(SqliteConnection& c, std::int64_t model_row,
                             const std::vector<StoredChart>& charts) {
  auto insert = c.prepare(
      "INSERT INTO charts (model_id, chart_index, chart_id, type, at_minimum, area_ratio, "
      "f_span_ratio, perimeter_short, perimeter_long, face_count, samples) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)");
  ASSERT_TRUE(insert) << insert.error().message;
  for (const StoredChart& chart : charts) {
    insert->reset();
    bind_chart_columns(*insert, model_row, chart);
    ASSERT_TRUE(insert->run());
  }
}

class SettingsMigration : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = ::testing::TempDir() + "reebdex_settings_migration_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".db";
    remove_files();
  }
  void TearDown() override { remove_files(); }
  void remove_files() {
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path_ + suffix);
  }

  // A version 1 file: collection "old" with two models stored as version 1 stored them, one of
  // them with signature version 1, and an empty collection "empty".
  void write_version_1_file() {
    Result<SqliteConnection> c = SqliteConnection::open(path_);
    ASSERT_TRUE(c) << c.error().message;
    ASSERT_TRUE(migrate_schema(*c, schema_migrations().first(1)));
    ASSERT_EQ(c->query_text("PRAGMA user_version").value(), "1");
    ASSERT_TRUE(c->execute(
        "INSERT INTO collections (name, created_at) VALUES ('old', '2026-11-01T00:00:00Z'), "
        "('empty', '2026-11-02T00:00:00Z')"));
    const std::int64_t collection = 1;
    for (const char* name : {"cat0", "dog0"}) {
      const auto mesh = tosca_mesh(name);
      auto a = analyse_mesh_bytes(mesh, MeshFormat::off);
      ASSERT_TRUE(a) << a.error().message;
      auto prepared = prepare_model({name, "animal", mesh, MeshFormat::off, &*a});
      ASSERT_TRUE(prepared) << prepared.error().message;
      auto row = insert_model(*c, collection, prepared->row);
      ASSERT_TRUE(row) << row.error().message;
      insert_version_1_charts(*c, *row, prepared->charts);
    }
    ASSERT_TRUE(c->execute("UPDATE models SET signature_version = 1 WHERE external_id = 'dog0'"));
  }

  std::string path_;
};

TEST_F(SettingsMigration, AVersion1FileGetsItsSettingsWrittenDown) {
  write_version_1_file();
  auto index = ModelIndex::open(path_);
  ASSERT_TRUE(index) << index.error().message;
  auto old = (*index)->collection("old");
  ASSERT_TRUE(old) << old.error().message;
  // Version 1's defaults are today's, but for the version of the oldest model, and but for
  // the settings added later: a version 1 index analysed every mesh whole, and refused what
  // cleaning could not mend instead of wrapping it. Its spectrum_vertices is 5,000, the default
  // when the setting came, not today's: a later default cannot change how it was built.
  CollectionSettings expected;
  expected.signature_version = 1;
  expected.analysis.simplify_above = 1'000'000'000;
  expected.analysis.repair = RepairMode::strict;
  expected.analysis.spectrum.eigenvalues = 0;
  expected.analysis.spectrum.max_vertices = 5000;
  expected.distance.method = RankingMethod::rcu;
  expected.automatic_rigid_weight = false;  // ranked by its charts alone, not `auto`
  EXPECT_EQ(setting_texts(old->settings), setting_texts(expected));
  EXPECT_EQ(old->settings_generation, 1);
  EXPECT_EQ(old->models, 2);
  auto empty = (*index)->collection("empty");
  ASSERT_TRUE(empty);
  EXPECT_EQ(empty->settings.signature_version, kSignatureVersion);
  EXPECT_EQ(setting_text(empty->settings, "persistence"), "0.07");

  // The migrated index serves: the stored cat0 finds itself, a reindex brings the version on.
  Catalog catalog(**index, {}, {});
  auto answer = catalog.search("old", tosca_mesh("cat0"), MeshFormat::off, 2);
  ASSERT_TRUE(answer) << answer.error().message;
  EXPECT_EQ(answer->collection->models.id(answer->ranked[0].index), "cat0");
  EXPECT_EQ(answer->ranked[0].distance, 0.0);
  auto mesh = catalog.mesh("old", "dog0");
  ASSERT_TRUE(mesh);
  EXPECT_EQ(mesh->bytes, tosca_mesh("dog0"));
  auto report = catalog.reindex("old", {});
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_EQ(report->changed_settings, std::vector<std::string>{"signature_version"});
  EXPECT_EQ(catalog.model("old", "dog0")->summary.signature_version, kSignatureVersion);
  EXPECT_EQ((*index)->collection("old")->settings.signature_version, kSignatureVersion);
}

TEST_F(SettingsMigration, SettingsSurviveAReopenExactly) {
  CollectionSettings settings;
  ASSERT_FALSE(set_settings(settings, {{"persistence", "0.123456789012345"},
                                       {"unmatched", "neutral"},
                                       {"normalise", "true"},
                                       {"max_vertices", "12345"}}));
  {
    auto index = ModelIndex::open(path_);
    ASSERT_TRUE(index);
    ASSERT_TRUE((*index)->create_collection("c", settings));
  }
  auto index = ModelIndex::open(path_);
  ASSERT_TRUE(index);
  EXPECT_EQ(setting_texts((*index)->collection("c")->settings), setting_texts(settings));
  EXPECT_EQ(setting_texts((*index)->snapshot()->find("c")->settings), setting_texts(settings));
  EXPECT_EQ((*index)->snapshot()->find("c")->settings.analysis.signature.persistence_fraction,
            0.123456789012345);
}

// An index written before simplify_above and repair existed has no row for them: its models were
// analysed whole and never wrapped, and so must its queries be.
TEST_F(SettingsMigration, ASettingAddedLaterReadsAsTheIndexWasBuilt) {
  {
    auto index = ModelIndex::open(path_);
    ASSERT_TRUE(index);
    ASSERT_TRUE((*index)->create_collection("c"));
  }
  {
    Result<SqliteConnection> c = SqliteConnection::open(path_);
    ASSERT_TRUE(c);
    // As a version-3 file without these settings has it (version 4's checksums not yet there).
    ASSERT_TRUE(
        c->execute("DELETE FROM collection_settings WHERE key IN ('simplify_above', 'repair', "
                   "'wrap_resolution', 'eigenvalues', 'spectrum_vertices', 'ranking', "
                   "'spectral_weight', '#checksum'); DROP TABLE model_checks; "
                   "DROP TABLE aliases; DROP TABLE thumbnails; DROP TABLE payloads; "
                   "DROP INDEX models_by_content; ALTER TABLE charts DROP COLUMN lower_node; "
                   "ALTER TABLE charts DROP COLUMN upper_node; DROP INDEX collections_by_uid; "
                   "ALTER TABLE collections DROP COLUMN uid; DROP TABLE rigid_terms; PRAGMA "
                   "user_version = 3"));
  }
  auto index = ModelIndex::open(path_);
  ASSERT_TRUE(index) << index.error().message;
  const CollectionSettings settings = (*index)->collection("c")->settings;
  EXPECT_EQ(setting_text(settings, "simplify_above"), "1000000000");
  EXPECT_EQ(setting_text(settings, "repair"), "strict");
  EXPECT_EQ(setting_text(settings, "wrap_resolution"), "64");
  // Made before the spectrum: no eigenvalues, ranked by charts alone.
  EXPECT_EQ(setting_text(settings, "eigenvalues"), "0");
  EXPECT_EQ(setting_text(settings, "ranking"), "rcu");
  EXPECT_EQ(setting_text(settings, "spectrum_vertices"), "5000");
  EXPECT_EQ(setting_text(settings, "spectral_weight"), "0.95");
}

// A collection written before spectral_distance existed (its checksum over the rows it had) read
// its spectra by L2 of their logarithms, and still does: a later default cannot reinterpret it.
// One created with another form keeps that form.
TEST_F(SettingsMigration, TheSpectralDistanceOfACollectionMadeBeforeTheChoiceIsLog) {
  CollectionSettings weyl;
  ASSERT_FALSE(set_settings(weyl, {{"spectral_distance", "weyl"}}));
  {
    auto index = ModelIndex::open(path_);
    ASSERT_TRUE(index);
    ASSERT_TRUE((*index)->create_collection("old", weyl));
    ASSERT_TRUE((*index)->create_collection("weyl", weyl));
  }
  {
    Result<SqliteConnection> c = SqliteConnection::open(path_);
    ASSERT_TRUE(c);
    ASSERT_TRUE(c->execute(
        "DELETE FROM collection_settings WHERE key = 'spectral_distance' AND collection_id = "
        "(SELECT id FROM collections WHERE name = 'old')"));
    ASSERT_TRUE(fill_settings_checksums(*c));  // as the code before the choice wrote them
  }
  auto index = ModelIndex::open(path_);
  ASSERT_TRUE(index) << index.error().message;
  EXPECT_EQ((*index)->collection("old")->settings.distance.spectral_form, SpectralForm::log_l2);
  EXPECT_EQ((*index)->snapshot()->find("old")->settings.distance.spectral_form,
            SpectralForm::log_l2);
  EXPECT_EQ((*index)->collection("weyl")->settings.distance.spectral_form, SpectralForm::weyl_l2);
}

// An index from before the spectrum (version 2, its settings rows as version 2 wrote them) ranks
// by charts alone and gives no spectral part; a reindex to the fused ranking stores every model's
// spectrum, and its searches then give both parts, the stored model finding itself at 0.
TEST_F(SettingsMigration, AnIndexFromBeforeTheSpectrumIsReindexedToTheFusedRanking) {
  write_version_1_file();
  {
    Result<SqliteConnection> c = SqliteConnection::open(path_);
    ASSERT_TRUE(c);
    ASSERT_TRUE(migrate_schema(*c, schema_migrations().first(2)));
  }
  auto index = ModelIndex::open(path_);
  ASSERT_TRUE(index) << index.error().message;
  Catalog catalog(**index, {}, {});
  auto before = catalog.search("old", tosca_mesh("cat0"), MeshFormat::off, 2);
  ASSERT_TRUE(before) << before.error().message;
  EXPECT_TRUE(before->query.log_spectrum.empty());
  EXPECT_EQ(before->ranked[0].spectral, std::numeric_limits<double>::max());
  EXPECT_EQ(before->ranked[1].distance, before->ranked[1].rcu);

  auto report = catalog.reindex("old", {{"ranking", "fused"}, {"eigenvalues", "20"}});
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_EQ(report->changed_settings,
            (std::vector<std::string>{"eigenvalues", "ranking", "signature_version"}));
  const auto old = (*index)->snapshot()->find("old");
  for (std::size_t m = 0; m < old->models.size(); ++m)
    EXPECT_EQ(old->models.charts(m).log_spectrum.size(), 20u);
  auto after = catalog.search("old", tosca_mesh("cat0"), MeshFormat::off, 2);
  ASSERT_TRUE(after) << after.error().message;
  EXPECT_EQ(after->collection->models.id(after->ranked[0].index), "cat0");
  EXPECT_EQ(after->ranked[0].distance, 0.0);
  EXPECT_EQ(after->ranked[0].spectral, 0.0);
  EXPECT_GT(after->ranked[1].spectral, 0.0);
  EXPECT_LT(after->ranked[1].spectral, 1e300);
  EXPECT_EQ(after->ranked[1].distance,
            fused_distance(after->ranked[1].rcu, after->ranked[1].spectral, 0.95));
}

// Since version 4 a lost row is damage, not an older file: the `ranking` row gone would otherwise
// read as its absent value, rcu, and the collection rank differently without a word.
TEST_F(SettingsMigration, ALostSettingRowIsRefusedAtOpen) {
  {
    auto index = ModelIndex::open(path_);
    ASSERT_TRUE(index);
    ASSERT_TRUE((*index)->create_collection("c"));
  }
  {
    Result<SqliteConnection> c = SqliteConnection::open(path_);
    ASSERT_TRUE(c);
    ASSERT_TRUE(c->execute("DELETE FROM collection_settings WHERE key = 'ranking'"));
  }
  auto index = ModelIndex::open(path_);
  ASSERT_FALSE(index);
  EXPECT_EQ(index.error().code, "storage_corrupt");
  EXPECT_NE(index.error().message.find("collection c: its settings do not match their checksum"),
            std::string::npos)
      << index.error().message;
}

TEST_F(SettingsMigration, ADamagedSettingIsRefusedAtOpen) {
  for (const char* damage : {"UPDATE collection_settings SET value = 'x' WHERE key = 'persistence'",
                             "DELETE FROM collection_settings WHERE key = 'unmatched'",
                             "INSERT INTO collection_settings VALUES (1, 'colour', 'red')"}) {
    remove_files();
    {
      auto index = ModelIndex::open(path_);
      ASSERT_TRUE(index);
      ASSERT_TRUE((*index)->create_collection("c"));
    }
    {
      Result<SqliteConnection> c = SqliteConnection::open(path_);
      ASSERT_TRUE(c);
      ASSERT_TRUE(c->execute(damage));
    }
    auto index = ModelIndex::open(path_);
    ASSERT_FALSE(index) << damage;
    EXPECT_EQ(index.error().code, "storage_corrupt") << damage;
    EXPECT_NE(index.error().message.find("collection c"), std::string::npos)
        << index.error().message;
  }
}

}  // namespace
}  // namespace reebdex
