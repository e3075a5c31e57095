// A write transaction that rolls itself back unless committed, so that every early return on
// an error leaves the database as it was.
#pragma once

#include "core/base/result.h"
#include "storage/sqlite_connection.h"

namespace reebdex {

class SqliteTransaction {
 public:
  // BEGIN IMMEDIATE: takes the write lock now, so a write never fails half-way for want of it.
  static Result<SqliteTransaction> begin(SqliteConnection& connection);

  SqliteTransaction(SqliteTransaction&& other) noexcept;
  SqliteTransaction& operator=(SqliteTransaction&&) = delete;
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;
  ~SqliteTransaction();

  // On failure the transaction is rolled back (by SQLite or by the destructor).
  Result<bool> commit();

 private:
  explicit SqliteTransaction(SqliteConnection& connection) : connection_(&connection) {}
  SqliteConnection* connection_ = nullptr;  // null once committed or moved from
};

}  // namespace reebdex
