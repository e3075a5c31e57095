// Whether the WAL beside an index belongs to it (docs/storage.md, Opening). SQLite replays any WAL
// whose own checksums hold into whatever file lies beside it: after `cp backup.db idx.db` it
// would write the old file's pages into the restored copy. So the WAL is first replayed into a
// private copy of both, and only a copy that comes out a whole index (SQLite's integrity_check, the
// same identity, and no damaged model that the file alone has whole: storage/index_opening.h)
// lets the real file be opened.
#pragma once

#include <string>

#include "core/base/result.h"
#include "storage/index_file_lock.h"

namespace reebdex {

// A private folder under the system's temporary one, removed with everything in it.
class ScratchFolder {
 public:
  static Result<ScratchFolder> make(const std::string& purpose);
  ScratchFolder(ScratchFolder&& other) noexcept;
  ScratchFolder& operator=(ScratchFolder&& other) noexcept;
  ~ScratchFolder();
  const std::string& path() const { return path_; }

 private:
  ScratchFolder() = default;
  void remove();
  std::string path_;
};

struct ReplayedCopy {
  ScratchFolder folder;
  std::string path;  // the copy with the WAL folded in (and no WAL beside it)
};

// Copies `path` (read through `lock`, held on it) and `path`-wal into a scratch folder, replays
// the WAL there and checks the result with integrity_check. "storage_stale_wal" when the copy is
// damaged: the message says what to do; the real files are never written.
Result<ReplayedCopy> replay_wal_on_copy(const std::string& path, IndexFileLock& lock);

// The refusal for a WAL whose replay damages the index, `why` saying how; `models_only` when
// the replay is a whole index but for damaged models (which --accept-wal may take).
Error stale_wal(const std::string& path, const std::string& why, bool models_only = false);

}  // namespace reebdex
