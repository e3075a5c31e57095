// One SQLite connection that closes itself. Knows nothing of reebdex's schema.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/base/result.h"
#include "storage/sqlite_statement.h"

struct sqlite3;

namespace reebdex {

// A file: URI that opens `path` (made absolute, percent-encoded) with the given query
// ("mode=ro&immutable=1").
std::string sqlite_file_uri(const std::string& path, const std::string& query);

class SqliteConnection {
 public:
  // Opens (creating if needed) the database file for reading and writing. Statements are
  // serialised by the caller, so SQLite's own per-connection mutex is left out.
  static Result<SqliteConnection> open(const std::string& path);
  // Opens the file read-only and immutable: SQLite takes no lock, reads no WAL and writes
  // nothing, not even a -shm file (the caller keeps writers out: storage/index_file_lock.h).
  static Result<SqliteConnection> open_immutable(const std::string& path);

  SqliteConnection(SqliteConnection&& other) noexcept;
  SqliteConnection& operator=(SqliteConnection&& other) noexcept;
  SqliteConnection(const SqliteConnection&) = delete;
  SqliteConnection& operator=(const SqliteConnection&) = delete;
  ~SqliteConnection();

  // Runs SQL text of one or more statements whose rows, if any, are not wanted.
  Result<bool> execute(const std::string& sql);
  Result<SqliteStatement> prepare(std::string_view sql);
  // The value of the first column of the first row, as text (for PRAGMAs that answer).
  Result<std::string> query_text(const std::string& sql);

  std::int64_t last_insert_rowid() const;
  // Rows the last INSERT, UPDATE or DELETE changed.
  std::int64_t changes() const;
  // False while a transaction is open.
  bool in_autocommit() const;
  sqlite3* handle() const { return db_; }

 private:
  explicit SqliteConnection(sqlite3* db) : db_(db) {}
  sqlite3* db_ = nullptr;
};

}  // namespace reebdex
