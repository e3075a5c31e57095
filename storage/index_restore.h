// Restoring an index file from a snapshot (docs/storage.md, Backup and restore), the safe way to
// do what `cp backup.db idx.db` does unsafely: the snapshot is checked as a whole index on a copy
// beside the file, a process holding the file is refused, and the file it replaces goes aside
// with its WAL (a WAL left beside a restored file would be replayed into it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace reebdex {

struct RestoreReport {
  std::int64_t collections = 0, models = 0;
  std::vector<std::string> moved_aside;  // the files the restore replaced, where they are kept
};

// "storage_busy" while another process holds `db` (even to read it); "snapshot_is_index" for the
// file itself (or a link to it), "snapshot_not_closed" for one with a WAL beside it; any refusal
// of opening `snapshot` (not an index, another program's, newer; damaged models:
// "snapshot_damaged"); "storage_error" for a failed copy, link or rename. On any failure `db` and
// its WAL are as they were. A `db` that is a symbolic link is resolved: the file it names is the
// one replaced.
Result<RestoreReport> restore_index(const std::string& snapshot, const std::string& db);

}  // namespace reebdex
