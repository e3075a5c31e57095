// Opening an index file (docs/storage.md, Opening): nothing is written before the file is
// accepted. Under a shared lock (storage/index_file_lock.h) the file's identity and schema are
// read without writing (storage/index_file_identity.h), a WAL beside it is replayed into a
// private copy first (storage/wal_replay_check.h), and only then is the writer connection opened,
// or, for commands that only read and for files that cannot be written, an immutable read-only
// one that writes nothing at all.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "core/base/result.h"
#include "storage/index_file_lock.h"
#include "storage/sqlite_connection.h"
#include "storage/wal_replay_check.h"

namespace reebdex {

struct IndexOpenOptions {
  bool create = true;                    // a missing file becomes a new index
  bool read_only = false;                // never write: the commands that only read
  bool read_only_if_unwritable = false;  // a file that cannot be written is opened read-only
  // A WAL whose replay damages models the file has whole is replayed all the same (the operator
  // knows it is this file's own): those models are served as damaged. A replay that fails
  // integrity_check or gives no index is still refused.
  bool accept_wal = false;
  // The loaded chart sets on the heap rather than in a file beside the index (storage/
  // chart_arena.h): for a machine with the memory to spare, or an index whose directory cannot
  // take the file.
  bool charts_on_heap = false;
  // Neither read nor write the charts companion (storage/chart_companion.h): serve
  // --no-charts-companion, for a disk without room for it.
  bool no_companion = false;
};

struct OpenedIndexFile {
  SqliteConnection connection;
  bool read_only = false;
  std::string unwritable;                // why the file cannot be written, when it cannot
  std::optional<IndexFileLock> lock;     // a read-only opening keeps writers out while it lives
  std::optional<ReplayedCopy> replayed;  // what a read-only opening of a file with a WAL reads
};

// The damaged models of an index as a load finds them: "collection/id" -> 1 for each named one,
// "collection" -> n for n lost rows (docs/storage.md, Damage).
using ModelDamage = std::map<std::string, std::int64_t>;

// Loads a file whose schema is this build's as a whole index would be loaded (every model's
// checksum) and answers its damage; an error is a file that cannot be loaded. Run on the
// replayed copy, and, when that has damage, on the file alone: only damage the WAL brings in
// refuses it (Opening, step 3).
using ReplayCheck = std::function<Result<ModelDamage>(SqliteConnection& file)>;

// "index_not_found" (missing, and not to be created), "storage_busy", "storage_foreign",
// "storage_corrupt" (no SQLite file, a newer schema), "storage_stale_wal", "storage_outdated"
// (a read-only opening of an older schema, which it may not convert), "read_only" (writes
// wanted on a file that cannot be written).
Result<OpenedIndexFile> open_index_file(const std::string& path, const IndexOpenOptions& options,
                                        const ReplayCheck& check_replay);

}  // namespace reebdex
