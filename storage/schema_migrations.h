// The index's schema and its forward migrations, keyed by PRAGMA user_version: migration i
// takes a database from version i to version i + 1, so an empty file (version 0) runs them all.
#pragma once

#include <span>
#include <string>

#include "core/base/result.h"
#include "storage/sqlite_connection.h"

namespace reebdex {

struct SchemaMigration {
  std::string description;
  std::string sql;  // one or more statements
  // Run after the SQL, in the same transaction: rows that SQL cannot compute. May be null.
  Result<bool> (*fill)(SqliteConnection& connection) = nullptr;
};

// reebdex's migrations, oldest first; their count is the schema version this build writes.
std::span<const SchemaMigration> schema_migrations();
int latest_schema_version();

// Brings the database to migrations.size(), each migration in its own transaction together with
// its new user_version, so a failed migration leaves the previous version intact. A version
// newer than the migrations known gives "storage_corrupt" (written by a newer reebdex). Returns
// the version found before migrating. Marks the file as reebdex's (PRAGMA application_id, see
// storage/index_file_identity.h) in the same transactions, or on its own if it was not yet.
Result<int> migrate_schema(SqliteConnection& connection,
                           std::span<const SchemaMigration> migrations);

}  // namespace reebdex
