// The index's one connection (docs/storage.md, One connection: SQLite 3.40 can corrupt a WAL
// database that two connections write or checkpoint at once). It holds the database file's lock
// exclusively for as long as it is open, so a second reebdex (a CLI run against the daemon's file,
// say) is refused with "storage_busy" instead of becoming a second writer.
#pragma once

#include <string>

#include "core/base/result.h"
#include "storage/sqlite_connection.h"

namespace reebdex {

// Opens the database with locking_mode=EXCLUSIVE, journal_mode=WAL (the WAL index in heap
// memory, no -shm file), synchronous=FULL (a COMMIT that returns is on disk), foreign_keys=ON
// (cascading deletes) and a busy timeout, and takes the lock.
Result<SqliteConnection> open_index_connection(const std::string& path);

}  // namespace reebdex
