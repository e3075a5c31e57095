#include "storage/sqlite_transaction.h"

#include <utility>

namespace reebdex {

Result<SqliteTransaction> SqliteTransaction::begin(SqliteConnection& connection) {
  Result<bool> begun = connection.execute("BEGIN IMMEDIATE");
  if (!begun) return begun.error();
  return SqliteTransaction(connection);
}

SqliteTransaction::SqliteTransaction(SqliteTransaction&& other) noexcept
    : connection_(std::exchange(other.connection_, nullptr)) {}

SqliteTransaction::~SqliteTransaction() {
  // Some failures (a full disk, an I/O error) make SQLite roll back on its own; a second
  // ROLLBACK would only fail with "no transaction is active".
  if (connection_ && !connection_->in_autocommit()) (void)connection_->execute("ROLLBACK");
}

Result<bool> SqliteTransaction::commit() {
  Result<bool> committed = connection_->execute("COMMIT");
  if (committed) connection_ = nullptr;
  return committed;
}

}  // namespace reebdex
