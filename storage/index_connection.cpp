#include "storage/index_connection.h"

#include <sqlite3.h>

namespace reebdex {
namespace {

// How long to wait for a lock held by another process before giving up. Only another process
// can hold one (this connection is the only one reebdex opens), so waiting long is pointless.
constexpr int kBusyTimeoutMs = 2000;

Result<bool> set_pragma(SqliteConnection& connection, const std::string& pragma,
                        const std::string& expected) {
  Result<std::string> answer = connection.query_text("PRAGMA " + pragma);
  if (!answer) return answer.error();
  if (!expected.empty() && *answer != expected)
    return make_error("storage_error", "PRAGMA " + pragma + " answered \"" + *answer +
                                           "\" instead of \"" + expected + "\"");
  return true;
}

// A busy database is locked by another process: say so, since SQLite's "database is locked"
// does not tell why.
Error explained(const SqliteConnection& connection, const std::string& path, Error error) {
  if ((sqlite3_errcode(connection.handle()) & 0xff) != SQLITE_BUSY) return error;
  error.message = path +
                  " is in use by another process (reebdex keeps one connection per index "
                  "file): " +
                  error.message;
  return error;
}

}  // namespace

Result<SqliteConnection> open_index_connection(const std::string& path) {
  Result<SqliteConnection> connection = SqliteConnection::open(path);
  if (!connection) return connection;
  sqlite3_busy_timeout(connection->handle(), kBusyTimeoutMs);
  // Exclusive locking must be chosen before WAL mode is first entered, so that the WAL index
  // lives in this process's memory and not in a -shm file other processes could map.
  for (const auto& [pragma, expected] :
       {std::pair<std::string, std::string>{"locking_mode = EXCLUSIVE", "exclusive"},
        {"journal_mode = WAL", "wal"},
        {"synchronous = FULL", ""},
        {"foreign_keys = ON", ""}}) {
    Result<bool> set = set_pragma(*connection, pragma, expected);
    if (!set) return explained(*connection, path, set.error());
  }
  // In WAL mode the exclusive lock is taken by the first write transaction; take it now, so
  // that a second process fails at open and not at its first write.
  Result<bool> locked = connection->execute("BEGIN IMMEDIATE; COMMIT");
  if (!locked) return explained(*connection, path, locked.error());
  return connection;
}

}  // namespace reebdex
