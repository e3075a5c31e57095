// A shared lock on an index file taken through SQLite's own VFS, so that it counts with every
// SQLite connection to the file, in this process or another: while it is held no writer can
// take the file (and none holds it now), and releasing it never drops the locks of another
// connection of this process (which closing a plain file descriptor of the file would: POSIX
// locks belong to the process). Checking a file before accepting it happens under this lock.
#pragma once

#include <memory>
#include <string>

#include "core/base/result.h"

struct sqlite3_file;

namespace reebdex {

class IndexFileLock {
 public:
  // "storage_busy" when another connection (a daemon, a CLI run) holds the file for writing;
  // "storage_error" when it cannot be opened for reading.
  static Result<IndexFileLock> take_shared(const std::string& path);
  // As take_shared, then exclusive: no other connection may even read the file meanwhile (a
  // restore replacing it).
  static Result<IndexFileLock> take_exclusive(const std::string& path);

  IndexFileLock(IndexFileLock&&) noexcept;
  IndexFileLock& operator=(IndexFileLock&&) noexcept;
  ~IndexFileLock();

  // The first `bytes` bytes of the file (fewer when it is shorter), read under the lock.
  Result<std::string> read_start(std::size_t bytes);
  // The whole file copied to `destination` (created; fsynced), read under the lock through the
  // VFS: a plain descriptor of the file, once closed, would drop this process's locks on it.
  Result<bool> copy_to(const std::string& destination);

 private:
  IndexFileLock() = default;
  static Result<IndexFileLock> take(const std::string& path, int open_flags);
  void release();
  std::unique_ptr<char[]> storage_;  // the VFS's sqlite3_file, of the size it asks for
  sqlite3_file* file_ = nullptr;
  const char* name_ = nullptr;  // sqlite3_create_filename's
  bool locked_ = false;
};

}  // namespace reebdex
