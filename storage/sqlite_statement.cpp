#include "storage/sqlite_statement.h"

#include <sqlite3.h>

#include <utility>

#include "storage/sqlite_error.h"

namespace reebdex {

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept
    : db_(other.db_),
      statement_(std::exchange(other.statement_, nullptr)),
      bind_failure_(other.bind_failure_) {}

SqliteStatement& SqliteStatement::operator=(SqliteStatement&& other) noexcept {
  if (this != &other) {
    sqlite3_finalize(statement_);
    db_ = other.db_;
    statement_ = std::exchange(other.statement_, nullptr);
    bind_failure_ = other.bind_failure_;
  }
  return *this;
}

SqliteStatement::~SqliteStatement() {
  sqlite3_finalize(statement_);
}

SqliteStatement& SqliteStatement::remember_bind(int code) {
  if (code != SQLITE_OK && bind_failure_ == 0) bind_failure_ = code;
  return *this;
}

SqliteStatement& SqliteStatement::bind_int64(int index, std::int64_t value) {
  return remember_bind(sqlite3_bind_int64(statement_, index, value));
}

SqliteStatement& SqliteStatement::bind_double(int index, double value) {
  return remember_bind(sqlite3_bind_double(statement_, index, value));
}

SqliteStatement& SqliteStatement::bind_text(int index, std::string_view text) {
  return remember_bind(sqlite3_bind_text64(statement_, index, text.data(), text.size(),
                                           SQLITE_TRANSIENT, SQLITE_UTF8));
}

SqliteStatement& SqliteStatement::bind_blob(int index, std::string_view bytes) {
  // A null pointer would bind NULL, not an empty BLOB.
  static constexpr char kEmpty = 0;
  const char* data = bytes.empty() ? &kEmpty : bytes.data();
  return remember_bind(
      sqlite3_bind_blob64(statement_, index, data, bytes.size(), SQLITE_TRANSIENT));
}

SqliteStatement& SqliteStatement::bind_null(int index) {
  return remember_bind(sqlite3_bind_null(statement_, index));
}

Result<bool> SqliteStatement::step() {
  if (bind_failure_ != 0) return sqlite_error(db_, bind_failure_, "binding a parameter");
  const int code = sqlite3_step(statement_);
  if (code == SQLITE_ROW) return true;
  if (code == SQLITE_DONE) return false;
  return sqlite_error(db_, sqlite3_extended_errcode(db_), "running a statement");
}

Result<bool> SqliteStatement::run() {
  for (;;) {
    Result<bool> row = step();
    if (!row) return row;
    if (!*row) return true;
  }
}

void SqliteStatement::reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
  bind_failure_ = 0;
}

bool SqliteStatement::column_is_null(int column) const {
  return sqlite3_column_type(statement_, column) == SQLITE_NULL;
}

std::int64_t SqliteStatement::column_int64(int column) const {
  return sqlite3_column_int64(statement_, column);
}

double SqliteStatement::column_double(int column) const {
  return sqlite3_column_double(statement_, column);
}

std::string SqliteStatement::column_text(int column) const {
  const unsigned char* text = sqlite3_column_text(statement_, column);
  const int size = sqlite3_column_bytes(statement_, column);
  return text ? std::string(reinterpret_cast<const char*>(text), std::size_t(size)) : std::string();
}

std::string_view SqliteStatement::column_blob(int column) const {
  const void* data = sqlite3_column_blob(statement_, column);
  const int size = sqlite3_column_bytes(statement_, column);
  return data ? std::string_view(static_cast<const char*>(data), std::size_t(size))
              : std::string_view();
}

}  // namespace reebdex
