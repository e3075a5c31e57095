// Whether a table's indexes hold exactly its rows (docs/storage.md, Opening). SQLite reads the
// models through their unique index: a stale page of it (a page of an older state written back,
// a lost write) hides a model from listing and GET while the table still has it, and lets a PUT
// of that id make a second row. PRAGMA quick_check does not look for this, and integrity_check
// reads the whole file, every mesh's overflow pages included: minutes for a large index. This
// compares, index by index, an order-independent digest of (rowid, indexed columns) read through
// the table with the same read through the index: one scan of each, no mesh read.
#pragma once

#include <string>

#include "core/base/result.h"
#include "storage/sqlite_connection.h"

namespace reebdex {

// "" when every index of `table` (but partial and expression ones, which it cannot compare)
// agrees with it; else which index does not, with its entry count and the table's rows.
Result<std::string> indexes_out_of_step(SqliteConnection& connection, const std::string& table);

// Checks the indexes of the index file's tables that have separate ones (collections, models).
// On a writable connection an index out of step is rebuilt from its table (REINDEX: safe when
// the table is right, and the table is what the checksums check) and checked again. Answers what
// was rebuilt and why ("" for nothing); "storage_corrupt" for a read-only opening (which never
// writes), or when a rebuild fails (the table holds two rows its unique index refuses), naming
// the index, `path` and the way out.
Result<std::string> mend_out_of_step_indexes(SqliteConnection& connection, const std::string& path,
                                             bool writable);

}  // namespace reebdex
