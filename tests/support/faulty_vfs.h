// A real SQLite VFS for tests that wraps the default one ("unix") and makes writes or syncs of
// database and WAL files fail on demand: from the Nth such call on, every one fails with a chosen
// SQLite code (SQLITE_FULL for a full disk, SQLITE_IOERR_WRITE, SQLITE_IOERR_FSYNC) until the
// plan is cleared, without touching the file. Everything else is the unix VFS's own behaviour.
// Registered as the process's default VFS for as long as the FaultyVfs object lives, so code
// that opens databases the ordinary way (storage/, ModelIndex::open) goes through it.
#pragma once

#include <sqlite3.h>

namespace reebdex::testing {

enum class FaultyCall { write, sync };

class FaultyVfs {
 public:
  FaultyVfs();
  ~FaultyVfs();
  FaultyVfs(const FaultyVfs&) = delete;
  FaultyVfs& operator=(const FaultyVfs&) = delete;

  // Counts calls from zero again; the `nth` (1-based) `call` and every later one fail with `code`.
  void fail_from(FaultyCall call, int nth, int code);
  // No more failures; counting goes on.
  void clear();
  // Writes and syncs of database and WAL files since the last fail_from or reset_counts.
  int writes() const { return writes_; }
  int syncs() const { return syncs_; }
  // How many calls were failed since the last fail_from.
  int failed() const { return failed_; }
  void reset_counts();

  // For the file wrapper: the code a call fails with, or SQLITE_OK to let it through.
  int next(FaultyCall call);
  sqlite3_vfs* unix_vfs() const { return unix_; }

 private:
  sqlite3_vfs* unix_ = nullptr;
  sqlite3_vfs vfs_{};
  bool armed_ = false;
  FaultyCall failing_ = FaultyCall::write;
  int nth_ = 0, code_ = SQLITE_OK;
  int writes_ = 0, syncs_ = 0, failed_ = 0;
};

}  // namespace reebdex::testing
