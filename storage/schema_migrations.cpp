#include "storage/schema_migrations.h"

#include <string>

#include "storage/index_file_identity.h"
#include "storage/model_check_table.h"
#include "storage/settings_table.h"
#include "storage/sqlite_transaction.h"

namespace reebdex {
namespace {

// Version 1. Models keep their uploaded mesh (compressed) so that the index can be rebuilt when
// the signature algorithm changes; the mesh is the last column because SQLite reads the columns
// after a large BLOB from its overflow pages, and loading the snapshot never needs the mesh.
// Charts are a WITHOUT ROWID table clustered by (model_id, chart_index): a model's charts are
// stored together, its primary key serves lookups and cascading deletes by model_id, and no
// separate index on charts(model_id) is needed. models' UNIQUE(collection_id, external_id)
// likewise serves lookups and cascades by collection.
const char* const kVersion1 = R"sql(
CREATE TABLE collections (
  id INTEGER PRIMARY KEY,
  name TEXT UNIQUE NOT NULL,
  created_at TEXT NOT NULL
);
CREATE TABLE models (
  id INTEGER PRIMARY KEY,
  collection_id INTEGER NOT NULL REFERENCES collections(id) ON DELETE CASCADE,
  external_id TEXT NOT NULL,
  label TEXT NOT NULL DEFAULT '',
  vertices INTEGER NOT NULL,
  faces INTEGER NOT NULL,
  genus INTEGER NOT NULL,
  surface_area REAL NOT NULL,
  content_hash TEXT NOT NULL,
  signature_version INTEGER NOT NULL,
  mesh_format TEXT NOT NULL,
  mesh_size INTEGER NOT NULL,
  created_at TEXT NOT NULL,
  mesh BLOB,
  UNIQUE (collection_id, external_id)
);
CREATE TABLE charts (
  model_id INTEGER NOT NULL REFERENCES models(id) ON DELETE CASCADE,
  chart_index INTEGER NOT NULL,
  chart_id INTEGER NOT NULL,
  type INTEGER NOT NULL CHECK (type IN (0, 1)),
  at_minimum INTEGER NOT NULL CHECK (at_minimum IN (0, 1)),
  area_ratio REAL NOT NULL,
  f_span_ratio REAL NOT NULL,
  perimeter_short REAL,
  perimeter_long REAL,
  face_count INTEGER NOT NULL,
  samples BLOB NOT NULL,
  PRIMARY KEY (model_id, chart_index)
) WITHOUT ROWID;
)sql";

// Version 2. Each collection keeps the settings its charts were made with (one row a setting, as
// the text of core/pipeline/collection_settings), and a generation that every reindex bumps, so a
// write analysed under older settings can tell. Existing collections get the defaults of the
// code that wrote version 1 files (spelled out here: later defaults must not rewrite history),
// and the oldest signature version among their models.
const char* const kVersion2 = R"sql(
CREATE TABLE collection_settings (
  collection_id INTEGER NOT NULL REFERENCES collections(id) ON DELETE CASCADE,
  key TEXT NOT NULL,
  value TEXT NOT NULL,
  PRIMARY KEY (collection_id, key)
) WITHOUT ROWID;
ALTER TABLE collections ADD COLUMN settings_generation INTEGER NOT NULL DEFAULT 1;
INSERT INTO collection_settings (collection_id, key, value)
  SELECT c.id, d.key, d.value FROM collections c, (
    SELECT 'persistence' AS key, '0.07' AS value UNION ALL
    SELECT 'feature_radius', '0.1' UNION ALL
    SELECT 'span_floor', '0.02' UNION ALL
    SELECT 'max_vertices', '2000000' UNION ALL
    SELECT 'max_faces', '8000000' UNION ALL
    SELECT 'min_vertices', '500' UNION ALL
    SELECT 'max_hole_area', '0.3' UNION ALL
    SELECT 'chart_metric', 'log' UNION ALL
    SELECT 'unmatched', 'constant' UNION ALL
    SELECT 'unmatched_price', '1' UNION ALL
    SELECT 'area_weight', 'true' UNION ALL
    SELECT 'attribute_weight', '0' UNION ALL
    SELECT 'normalise', 'false' UNION ALL
    SELECT 'split_disks', 'false') d;
INSERT INTO collection_settings (collection_id, key, value)
  SELECT c.id, 'signature_version',
         CAST(COALESCE((SELECT MIN(m.signature_version) FROM models m WHERE m.collection_id = c.id),
                       2) AS TEXT)
  FROM collections c;
)sql";

// Version 3. Each model's Laplace-Beltrami eigenvalues (storage/spectrum_table.h), in a table of
// their own: a column added to models would come after the mesh BLOB, which loading the snapshot
// must not read through. Models stored before have no row; their collections read
// eigenvalues = 0 and method = rcu (core/pipeline/collection_settings.cpp), as they were made.
const char* const kVersion3 = R"sql(
CREATE TABLE spectra (
  model_id INTEGER PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  eigenvalues BLOB NOT NULL
);
)sql";

// Version 4. Each model's checksum (storage/model_check.h), checked when the snapshot loads so that
// a damaged page is never served as if whole, and each collection's settings' (a "#checksum" row
// among them, storage/settings_table.h). What was stored before gets its checksums from its rows
// as they read at migration (fill_checksums).
const char* const kVersion4 = R"sql(
CREATE TABLE model_checks (
  model_id INTEGER PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  collection_id INTEGER NOT NULL,
  checksum INTEGER NOT NULL
);
)sql";

// Version 5. Aliases: names that point at a collection (storage/alias_table.h). A collection that
// an alias points at cannot be deleted (the reference holds it), so an alias never dangles.
const char* const kVersion5 = R"sql(
CREATE TABLE aliases (
  name TEXT PRIMARY KEY,
  collection_id INTEGER NOT NULL REFERENCES collections(id),
  updated_at TEXT NOT NULL
) WITHOUT ROWID;
)sql";

// Version 6. Each model's thumbnail (storage/thumbnail_table.h) and its payload, the JSON object a
// user keeps with it (storage/payload_table.h): tables of their own, like the spectra, so that
// loading never reads through the mesh BLOB. Models stored before have neither: a reindex makes
// their thumbnails. And an index of the models by their bytes' hash, so that an upload without an
// id finds the model that has its bytes already without a scan of the collection.
const char* const kVersion6 = R"sql(
CREATE TABLE thumbnails (
  model_id INTEGER PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  png BLOB NOT NULL
);
CREATE TABLE payloads (
  model_id INTEGER PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  payload TEXT NOT NULL
);
CREATE INDEX models_by_content ON models (collection_id, content_hash);
)sql";

// Version 7. Each chart's arc of the Reeb graph (its two nodes), which partial search's sub-graph
// matching reads (core/matching/part_matcher.h). Charts stored before have none until a reindex:
// partial search matches them without the adjacency constraint.
const char* const kVersion7 = R"sql(
ALTER TABLE charts ADD COLUMN lower_node INTEGER;
ALTER TABLE charts ADD COLUMN upper_node INTEGER;
)sql";

// Version 8. Each collection's identity, never reused (storage/collection_table.h): names and
// row ids are reused once a collection is deleted, and settings generations start at 1 for every
// new collection, so a write, reindex or import prepared against a deleted collection could not
// tell a new one of the same name from it. 128 random bits from SQLite's generator, which is
// seeded from the system's randomness; collections stored before get theirs here.
const char* const kVersion8 = R"sql(
ALTER TABLE collections ADD COLUMN uid TEXT;
UPDATE collections SET uid = lower(hex(randomblob(16)));
CREATE UNIQUE INDEX collections_by_uid ON collections (uid);
)sql";

// Version 9. Each model's rigid terms (storage/rigid_table.h): its panoramic views and D2
// histogram, with the version of the descriptor that made them, in a table of their own like the
// spectra. Models stored before have no row: ranked without the rigid term (fused leaves it out,
// rigid alone ranks them last) until a reindex, which analyses their stored meshes again.
const char* const kVersion9 = R"sql(
CREATE TABLE rigid_terms (
  model_id INTEGER PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  version INTEGER NOT NULL,
  panorama BLOB NOT NULL,
  d2 BLOB NOT NULL
);
)sql";

// Version 10. The index's generation (storage/index_generation.h): a random value every write
// to a table the load reads changes, by triggers, so that no writer (reebdex's, the sqlite3
// shell's, a restore's) can change a model without it. The charts companion is trusted only
// for the generation it was written at. Random, not a counter: a restored backup whose writes
// then went another way would reach the same count with other rows.
std::string version10_sql() {
  std::string sql =
      "CREATE TABLE IF NOT EXISTS index_generation (\n"
      "  id INTEGER PRIMARY KEY CHECK (id = 1),\n"
      "  value INTEGER NOT NULL\n"
      ");\n"
      "INSERT OR IGNORE INTO index_generation (id, value) VALUES (1, random());\n";
  for (const char* table : {"collections", "collection_settings", "models", "charts", "spectra",
                            "model_checks", "payloads", "rigid_terms"})
    for (const char* change : {"INSERT", "UPDATE", "DELETE"})
      sql += std::string("CREATE TRIGGER IF NOT EXISTS ") + table + "_" + change +
             "_generation AFTER " + change + " ON " + table +
             " BEGIN UPDATE index_generation SET value = random() WHERE id = 1; END;\n";
  return sql;
}

// Migration 4's rows: the checksums of what was stored before it.
Result<bool> fill_checksums(SqliteConnection& connection) {
  Result<bool> done = fill_model_checks(connection, RigidTermsTable::absent);
  if (done) done = fill_settings_checksums(connection);
  return done;
}

std::string mark_file_sql() {
  return "PRAGMA application_id = " + std::to_string(kReebdexApplicationId);
}

Result<int> user_version(SqliteConnection& connection) {
  Result<SqliteStatement> statement = connection.prepare("PRAGMA user_version");
  if (!statement) return statement.error();
  Result<bool> row = statement->step();
  if (!row) return row.error();
  return *row ? static_cast<int>(statement->column_int64(0)) : 0;
}

Result<bool> apply(SqliteConnection& connection, const SchemaMigration& migration,
                   int new_version) {
  Result<SqliteTransaction> transaction = SqliteTransaction::begin(connection);
  if (!transaction) return transaction.error();
  Result<bool> done = connection.execute(migration.sql);
  if (done && migration.fill) done = migration.fill(connection);
  if (!done) {
    return make_error(done.error().code, "migrating the schema to version " +
                                             std::to_string(new_version) + " (" +
                                             migration.description + "): " + done.error().message);
  }
  // PRAGMA takes no bound parameters; the version is a number we made.
  done = connection.execute("PRAGMA user_version = " + std::to_string(new_version) + "; " +
                            mark_file_sql());
  if (!done) return done;
  return transaction->commit();
}

}  // namespace

std::span<const SchemaMigration> schema_migrations() {
  static const SchemaMigration kMigrations[] = {
      {"collections, models and charts", kVersion1},
      {"the settings of each collection", kVersion2},
      {"the spectrum of each model", kVersion3},
      {"the checksums of each model and of each collection's settings", kVersion4, fill_checksums},
      {"aliases of collections", kVersion5},
      {"thumbnails and payloads of models", kVersion6},
      {"the Reeb graph arc of each chart", kVersion7},
      {"an identity of each collection, never reused", kVersion8},
      {"the rigid terms of each model", kVersion9},
      {"the index's generation, changed by every write", version10_sql()},
  };
  return kMigrations;
}

int latest_schema_version() {
  return static_cast<int>(schema_migrations().size());
}

Result<int> migrate_schema(SqliteConnection& connection,
                           std::span<const SchemaMigration> migrations) {
  Result<int> found = user_version(connection);
  if (!found) return found;
  const int known = static_cast<int>(migrations.size());
  if (*found > known || *found < 0) {
    return make_error("storage_corrupt", "the index has schema version " + std::to_string(*found) +
                                             ", this reebdex knows up to " + std::to_string(known) +
                                             " (written by a newer reebdex?)");
  }
  for (int version = *found; version < known; ++version) {
    Result<bool> done = apply(connection, migrations[std::size_t(version)], version + 1);
    if (!done) return done.error();
  }
  Result<std::string> mark = connection.query_text("PRAGMA application_id");
  if (!mark) return mark.error();
  if (*mark != std::to_string(kReebdexApplicationId)) {
    Result<bool> marked = connection.execute(mark_file_sql());
    if (!marked) return marked.error();
  }
  return found;
}

}  // namespace reebdex
