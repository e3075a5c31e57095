#include "storage/sqlite_connection.h"

#include <sqlite3.h>

#include <cctype>
#include <filesystem>
#include <utility>

#include "storage/sqlite_error.h"

namespace reebdex {

std::string sqlite_file_uri(const std::string& path, const std::string& query) {
  const std::string absolute = std::filesystem::absolute(path).string();
  std::string uri = "file:";
  static const char kHex[] = "0123456789ABCDEF";
  for (unsigned char c : absolute) {
    if (std::isalnum(c) || c == '/' || c == '.' || c == '-' || c == '_' || c == '~') {
      uri += char(c);
    } else {
      uri += '%';
      uri += kHex[c >> 4];
      uri += kHex[c & 15];
    }
  }
  return uri + "?" + query;
}

Result<SqliteConnection> SqliteConnection::open(const std::string& path) {
  sqlite3* db = nullptr;
  const int flags =
      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_EXRESCODE;
  const int code = sqlite3_open_v2(path.c_str(), &db, flags, nullptr);
  SqliteConnection connection(db);  // closes db even when opening failed
  if (code != SQLITE_OK) return sqlite_error(db, code, "opening " + path);
  return connection;
}

Result<SqliteConnection> SqliteConnection::open_immutable(const std::string& path) {
  sqlite3* db = nullptr;
  const int flags =
      SQLITE_OPEN_READONLY | SQLITE_OPEN_URI | SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_EXRESCODE;
  const int code =
      sqlite3_open_v2(sqlite_file_uri(path, "mode=ro&immutable=1").c_str(), &db, flags, nullptr);
  SqliteConnection connection(db);
  if (code != SQLITE_OK) return sqlite_error(db, code, "opening " + path + " read-only");
  return connection;
}

SqliteConnection::SqliteConnection(SqliteConnection&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)) {}

SqliteConnection& SqliteConnection::operator=(SqliteConnection&& other) noexcept {
  if (this != &other) {
    sqlite3_close_v2(db_);
    db_ = std::exchange(other.db_, nullptr);
  }
  return *this;
}

// Closing the last connection checkpoints the WAL into the database file and removes it.
SqliteConnection::~SqliteConnection() {
  sqlite3_close_v2(db_);
}

Result<bool> SqliteConnection::execute(const std::string& sql) {
  const int code = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr);
  if (code != SQLITE_OK) return sqlite_error(db_, sqlite3_extended_errcode(db_), "running SQL");
  return true;
}

Result<SqliteStatement> SqliteConnection::prepare(std::string_view sql) {
  sqlite3_stmt* statement = nullptr;
  const int code =
      sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &statement, nullptr);
  SqliteStatement owned(db_, statement);
  if (code != SQLITE_OK) return sqlite_error(db_, code, "preparing a statement");
  return owned;
}

Result<std::string> SqliteConnection::query_text(const std::string& sql) {
  Result<SqliteStatement> statement = prepare(sql);
  if (!statement) return statement.error();
  Result<bool> row = statement->step();
  if (!row) return row.error();
  if (!*row) return std::string();
  return statement->column_text(0);
}

std::int64_t SqliteConnection::last_insert_rowid() const {
  return sqlite3_last_insert_rowid(db_);
}

std::int64_t SqliteConnection::changes() const {
  return sqlite3_changes(db_);
}

bool SqliteConnection::in_autocommit() const {
  return sqlite3_get_autocommit(db_) != 0;
}

}  // namespace reebdex
