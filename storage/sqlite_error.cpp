#include "storage/sqlite_error.h"

#include <sqlite3.h>

#include <string>

namespace reebdex {

Error sqlite_error(sqlite3* db, int code, std::string_view doing) {
  const int primary = code & 0xff;
  // The connection's message is more specific ("UNIQUE constraint failed: ..."), but only if
  // the connection's last error is this one.
  const bool connection_knows = db != nullptr && sqlite3_extended_errcode(db) == code;
  std::string message(doing);
  message += ": ";
  message += connection_knows ? sqlite3_errmsg(db) : sqlite3_errstr(code);
  const char* kind = "storage_error";
  if (primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB) kind = "storage_corrupt";
  if (primary == SQLITE_BUSY || primary == SQLITE_LOCKED) kind = "storage_busy";
  if (primary == SQLITE_FULL) kind = "storage_full";
  return make_error(kind, std::move(message));
}

}  // namespace reebdex
