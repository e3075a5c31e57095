#include "storage/index_file_lock.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>
#include <vector>

namespace reebdex {
namespace {

Error lock_refusal(const std::string& path, int code) {
  if ((code & 0xff) != SQLITE_BUSY)
    return make_error("storage_error",
                      "cannot lock " + path + ": " + std::string(sqlite3_errstr(code)));
  return make_error("storage_busy", path +
                                        " is in use by another process (reebdex keeps one "
                                        "connection per index file)");
}

}  // namespace

Result<IndexFileLock> IndexFileLock::take_shared(const std::string& path) {
  return take(path, SQLITE_OPEN_READONLY);
}

Result<IndexFileLock> IndexFileLock::take(const std::string& path, int open_flags) {
  sqlite3_vfs* vfs = sqlite3_vfs_find(nullptr);
  if (!vfs) return make_error("storage_error", "SQLite has no file system layer");
  IndexFileLock lock;
  lock.storage_ = std::make_unique<char[]>(std::size_t(vfs->szOsFile));
  auto* file = reinterpret_cast<sqlite3_file*>(lock.storage_.get());
  int flags = 0;
  // A name as SQLite makes them (the VFS may look for URI parameters after it), kept for the
  // file's life.
  lock.name_ = sqlite3_create_filename(path.c_str(), (path + "-journal").c_str(),
                                       (path + "-wal").c_str(), 0, nullptr);
  if (!lock.name_) return make_error("storage_error", "out of memory");
  int code = vfs->xOpen(vfs, lock.name_, file, SQLITE_OPEN_MAIN_DB | open_flags, &flags);
  if (code != SQLITE_OK) {
    if (file->pMethods) file->pMethods->xClose(file);
    return make_error("storage_error",
                      "cannot open " + path + " to lock it (" + sqlite3_errstr(code) + ")");
  }
  lock.file_ = file;
  code = file->pMethods->xLock(file, SQLITE_LOCK_SHARED);
  if (code != SQLITE_OK) return lock_refusal(path, code);
  lock.locked_ = true;
  return lock;
}

Result<IndexFileLock> IndexFileLock::take_exclusive(const std::string& path) {
  // A write lock needs a descriptor open for writing (nothing is written through it).
  Result<IndexFileLock> lock = take(path, SQLITE_OPEN_READWRITE);
  if (!lock) return lock;
  for (int level : {SQLITE_LOCK_RESERVED, SQLITE_LOCK_EXCLUSIVE}) {
    const int code = lock->file_->pMethods->xLock(lock->file_, level);
    if (code != SQLITE_OK) return lock_refusal(path, code);
  }
  return lock;
}

IndexFileLock::IndexFileLock(IndexFileLock&& other) noexcept
    : storage_(std::move(other.storage_)),
      file_(std::exchange(other.file_, nullptr)),
      name_(std::exchange(other.name_, nullptr)),
      locked_(std::exchange(other.locked_, false)) {}

IndexFileLock& IndexFileLock::operator=(IndexFileLock&& other) noexcept {
  if (this != &other) {
    release();
    storage_ = std::move(other.storage_);
    file_ = std::exchange(other.file_, nullptr);
    name_ = std::exchange(other.name_, nullptr);
    locked_ = std::exchange(other.locked_, false);
  }
  return *this;
}

IndexFileLock::~IndexFileLock() {
  release();
}

void IndexFileLock::release() {
  if (file_) {
    if (locked_) file_->pMethods->xUnlock(file_, SQLITE_LOCK_NONE);
    file_->pMethods->xClose(file_);
  }
  file_ = nullptr;
  locked_ = false;
  sqlite3_free_filename(name_);
  name_ = nullptr;
}

Result<std::string> IndexFileLock::read_start(std::size_t bytes) {
  sqlite3_int64 size = 0;
  if (file_->pMethods->xFileSize(file_, &size) != SQLITE_OK)
    return make_error("storage_error", "cannot read the size of the index file");
  std::string start(std::min<std::size_t>(bytes, std::size_t(size)), '\0');
  if (start.empty()) return start;
  const int code = file_->pMethods->xRead(file_, start.data(), int(start.size()), 0);
  if (code != SQLITE_OK) return make_error("storage_error", "cannot read the index file's header");
  return start;
}

Result<bool> IndexFileLock::copy_to(const std::string& destination) {
  sqlite3_int64 size = 0;
  if (file_->pMethods->xFileSize(file_, &size) != SQLITE_OK)
    return make_error("storage_error", "cannot read the size of the index file");
  const int out = ::open(destination.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (out < 0)
    return make_error("storage_error",
                      "cannot create " + destination + ": " + std::strerror(errno));
  constexpr sqlite3_int64 kChunk = 1 << 20;
  std::vector<char> buffer(kChunk);
  std::string failure;
  for (sqlite3_int64 at = 0; at < size && failure.empty(); at += kChunk) {
    const int n = int(std::min(kChunk, size - at));
    if (file_->pMethods->xRead(file_, buffer.data(), n, at) != SQLITE_OK) {
      failure = "cannot read the index file";
    } else {
      for (int written = 0; written < n && failure.empty();) {
        const ssize_t w = ::write(out, buffer.data() + written, std::size_t(n - written));
        if (w < 0 && errno != EINTR) failure = std::string("writing: ") + std::strerror(errno);
        if (w > 0) written += int(w);
      }
    }
  }
  if (failure.empty() && ::fsync(out) != 0) failure = std::string("fsync: ") + std::strerror(errno);
  ::close(out);
  if (!failure.empty())
    return make_error("storage_error", "copying to " + destination + ": " + failure);
  return true;
}

}  // namespace reebdex
