// A prepared SQLite statement that finalises itself: bind parameters (1-based, as SQLite
// numbers them), step through rows, read columns (0-based). A failed bind is remembered and
// reported by the next step, so call sites can chain binds without checking each one.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/base/result.h"

struct sqlite3;
struct sqlite3_stmt;

namespace reebdex {

class SqliteStatement {
 public:
  SqliteStatement(sqlite3* db, sqlite3_stmt* statement) : db_(db), statement_(statement) {}
  SqliteStatement(SqliteStatement&& other) noexcept;
  SqliteStatement& operator=(SqliteStatement&& other) noexcept;
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;
  ~SqliteStatement();

  SqliteStatement& bind_int64(int index, std::int64_t value);
  SqliteStatement& bind_double(int index, double value);
  SqliteStatement& bind_text(int index, std::string_view text);   // copied by SQLite
  SqliteStatement& bind_blob(int index, std::string_view bytes);  // copied by SQLite
  SqliteStatement& bind_null(int index);

  // true: a row is ready to be read; false: the statement has finished.
  Result<bool> step();
  // Steps to the end, for statements that return no rows (INSERT, UPDATE, DELETE, DDL).
  Result<bool> run();
  // Ready to bind and step again (bindings cleared).
  void reset();

  bool column_is_null(int column) const;
  std::int64_t column_int64(int column) const;
  double column_double(int column) const;
  std::string column_text(int column) const;
  // Valid until the next step or reset.
  std::string_view column_blob(int column) const;

 private:
  SqliteStatement& remember_bind(int code);

  sqlite3* db_ = nullptr;
  sqlite3_stmt* statement_ = nullptr;
  int bind_failure_ = 0;  // SQLite result code of the first failed bind since the last reset
};

}  // namespace reebdex
