// Reading and writing rows of the rigid_terms table (see schema_migrations.cpp, version 9): each
// model's panoramic views and D2 histogram as little-endian IEEE float32 BLOBs, with the
// descriptor version that made them. A model stored without them has no row.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "core/base/result.h"
#include "storage/sqlite_connection.h"
#include "storage/sqlite_statement.h"
#include "storage/stored_rigid_terms.h"

namespace reebdex {

// Replaces the model's rigid terms; empty ones delete its row. "storage_error" for terms a load
// would refuse (a value that is not finite and non-negative, a length that is not the version's).
Result<bool> write_rigid_terms(SqliteConnection& connection, std::int64_t model_row,
                               const StoredRigidTerms& terms);

// A rigid_terms row's columns as terms (no row: none). "model_damaged" for a BLOB whose length is
// not a multiple of 4 bytes, or not the size this version's descriptors have, or a value that is
// not a finite non-negative number.
struct RigidTermsColumns {
  std::int64_t version = 0;
  std::string_view panorama, d2;
};
Result<StoredRigidTerms> decode_rigid_terms(const std::optional<RigidTermsColumns>& row,
                                            std::int64_t model_row);

// Reads the rigid terms of one model after another with one prepared statement.
class RigidTermsReader {
 public:
  static Result<RigidTermsReader> prepare(SqliteConnection& connection);
  // None when the model has none; "model_damaged" as decode_rigid_terms.
  Result<StoredRigidTerms> terms_of(std::int64_t model_row);

 private:
  explicit RigidTermsReader(SqliteStatement statement) : statement_(std::move(statement)) {}
  SqliteStatement statement_;
};

}  // namespace reebdex
