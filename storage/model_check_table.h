// Reading and writing rows of the model_checks table (see schema_migrations.cpp, version 4): each
// model's checksum (storage/model_check.h), with its collection so that a model whose row is lost
// can still be counted against the collection it belonged to.
#pragma once

#include <cstdint>
#include <map>
#include <optional>

#include "core/base/result.h"
#include "storage/sqlite_connection.h"
#include "storage/sqlite_statement.h"

namespace reebdex {

Result<bool> write_model_check(SqliteConnection& connection, std::int64_t model_row,
                               std::int64_t collection_row, std::uint32_t checksum);

// Check rows whose model row is gone (a damaged models page), counted by collection row.
Result<std::map<std::int64_t, std::int64_t>> lost_models(SqliteConnection& connection);

// Every check row of the collection, those of its lost models included (its models' own go with
// them by ON DELETE CASCADE).
Result<bool> forget_collection_checks(SqliteConnection& connection, std::int64_t collection_row);

// Whether the file has the rigid_terms table yet (version 9): migration 4 runs before it is made.
enum class RigidTermsTable { absent, present };

// The version-4 migration's second step: a check row for every model that has none (all of them
// then; bench copies later), from its rows as they read now (a model whose charts cannot be read
// gets none, and loads as damaged).
Result<bool> fill_model_checks(SqliteConnection& connection,
                               RigidTermsTable rigid_terms = RigidTermsTable::present);

}  // namespace reebdex
