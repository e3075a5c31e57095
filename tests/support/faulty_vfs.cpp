#include "support/faulty_vfs.h"

#include <cstddef>
#include <stdexcept>

namespace reebdex::testing {
namespace {

constexpr const char* kName = "reebdex-faulty";

// What SQLite allocates per open file (szOsFile bytes): this header, then the real file.
struct FaultyFile {
  sqlite3_file base;
  FaultyVfs* faults;  // null for files whose calls are neither counted nor failed
  sqlite3_file* real() { return reinterpret_cast<sqlite3_file*>(this + 1); }
};
static_assert(sizeof(FaultyFile) % alignof(std::max_align_t) == 0);

FaultyFile* faulty(sqlite3_file* file) {
  return reinterpret_cast<FaultyFile*>(file);
}
sqlite3_file* real(sqlite3_file* file) {
  return faulty(file)->real();
}
const sqlite3_io_methods& real_methods(sqlite3_file* file) {
  return *real(file)->pMethods;
}

int injected(sqlite3_file* file, FaultyCall call) {
  FaultyVfs* faults = faulty(file)->faults;
  return faults ? faults->next(call) : SQLITE_OK;
}

// ---- the file's methods: the unix file's, with writes and syncs going through the plan ----

int file_close(sqlite3_file* file) {
  return real(file)->pMethods ? real_methods(file).xClose(real(file)) : SQLITE_OK;
}
int file_read(sqlite3_file* file, void* buffer, int amount, sqlite3_int64 offset) {
  return real_methods(file).xRead(real(file), buffer, amount, offset);
}
int file_write(sqlite3_file* file, const void* buffer, int amount, sqlite3_int64 offset) {
  if (int code = injected(file, FaultyCall::write)) return code;
  return real_methods(file).xWrite(real(file), buffer, amount, offset);
}
int file_truncate(sqlite3_file* file, sqlite3_int64 size) {
  return real_methods(file).xTruncate(real(file), size);
}
int file_sync(sqlite3_file* file, int flags) {
  if (int code = injected(file, FaultyCall::sync)) return code;
  return real_methods(file).xSync(real(file), flags);
}
int file_size(sqlite3_file* file, sqlite3_int64* size) {
  return real_methods(file).xFileSize(real(file), size);
}
int file_lock(sqlite3_file* file, int level) {
  return real_methods(file).xLock(real(file), level);
}
int file_unlock(sqlite3_file* file, int level) {
  return real_methods(file).xUnlock(real(file), level);
}
int file_check_reserved_lock(sqlite3_file* file, int* out) {
  return real_methods(file).xCheckReservedLock(real(file), out);
}
int file_control(sqlite3_file* file, int op, void* argument) {
  return real_methods(file).xFileControl(real(file), op, argument);
}
int file_sector_size(sqlite3_file* file) {
  return real_methods(file).xSectorSize(real(file));
}
int file_device_characteristics(sqlite3_file* file) {
  return real_methods(file).xDeviceCharacteristics(real(file));
}
int file_shm_map(sqlite3_file* file, int page, int size, int extend, void volatile** out) {
  return real_methods(file).xShmMap(real(file), page, size, extend, out);
}
int file_shm_lock(sqlite3_file* file, int offset, int n, int flags) {
  return real_methods(file).xShmLock(real(file), offset, n, flags);
}
void file_shm_barrier(sqlite3_file* file) {
  real_methods(file).xShmBarrier(real(file));
}
int file_shm_unmap(sqlite3_file* file, int delete_flag) {
  return real_methods(file).xShmUnmap(real(file), delete_flag);
}
int file_fetch(sqlite3_file* file, sqlite3_int64 offset, int amount, void** out) {
  return real_methods(file).xFetch(real(file), offset, amount, out);
}
int file_unfetch(sqlite3_file* file, sqlite3_int64 offset, void* pointer) {
  return real_methods(file).xUnfetch(real(file), offset, pointer);
}

const sqlite3_io_methods kFileMethods = {
    3,
    file_close,
    file_read,
    file_write,
    file_truncate,
    file_sync,
    file_size,
    file_lock,
    file_unlock,
    file_check_reserved_lock,
    file_control,
    file_sector_size,
    file_device_characteristics,
    file_shm_map,
    file_shm_lock,
    file_shm_barrier,
    file_shm_unmap,
    file_fetch,
    file_unfetch,
};

// ---- the VFS's methods: the unix VFS's, with open wrapping the file ----

FaultyVfs& faults_of(sqlite3_vfs* vfs) {
  return *static_cast<FaultyVfs*>(vfs->pAppData);
}
sqlite3_vfs* unix_of(sqlite3_vfs* vfs) {
  return faults_of(vfs).unix_vfs();
}

int vfs_open(sqlite3_vfs* vfs, const char* name, sqlite3_file* file, int flags, int* out_flags) {
  FaultyFile* wrapper = faulty(file);
  wrapper->base.pMethods = nullptr;
  wrapper->faults = nullptr;
  sqlite3_vfs* unix_vfs = unix_of(vfs);
  const int code = unix_vfs->xOpen(unix_vfs, name, wrapper->real(), flags, out_flags);
  if (code != SQLITE_OK || wrapper->real()->pMethods == nullptr) return code;
  // The unix VFS's io methods are version 3; an older file would lack methods this one forwards.
  if (wrapper->real()->pMethods->iVersion < 3) {
    wrapper->real()->pMethods->xClose(wrapper->real());
    return SQLITE_CANTOPEN;
  }
  if (flags & (SQLITE_OPEN_MAIN_DB | SQLITE_OPEN_WAL)) wrapper->faults = &faults_of(vfs);
  wrapper->base.pMethods = &kFileMethods;
  return SQLITE_OK;
}
int vfs_delete(sqlite3_vfs* vfs, const char* name, int sync_dir) {
  return unix_of(vfs)->xDelete(unix_of(vfs), name, sync_dir);
}
int vfs_access(sqlite3_vfs* vfs, const char* name, int flags, int* out) {
  return unix_of(vfs)->xAccess(unix_of(vfs), name, flags, out);
}
int vfs_full_pathname(sqlite3_vfs* vfs, const char* name, int size, char* out) {
  return unix_of(vfs)->xFullPathname(unix_of(vfs), name, size, out);
}
void* vfs_dl_open(sqlite3_vfs* vfs, const char* name) {
  return unix_of(vfs)->xDlOpen(unix_of(vfs), name);
}
void vfs_dl_error(sqlite3_vfs* vfs, int size, char* out) {
  unix_of(vfs)->xDlError(unix_of(vfs), size, out);
}
void (*vfs_dl_sym(sqlite3_vfs* vfs, void* library, const char* symbol))(void) {
  return unix_of(vfs)->xDlSym(unix_of(vfs), library, symbol);
}
void vfs_dl_close(sqlite3_vfs* vfs, void* library) {
  unix_of(vfs)->xDlClose(unix_of(vfs), library);
}
int vfs_randomness(sqlite3_vfs* vfs, int size, char* out) {
  return unix_of(vfs)->xRandomness(unix_of(vfs), size, out);
}
int vfs_sleep(sqlite3_vfs* vfs, int microseconds) {
  return unix_of(vfs)->xSleep(unix_of(vfs), microseconds);
}
int vfs_current_time(sqlite3_vfs* vfs, double* out) {
  return unix_of(vfs)->xCurrentTime(unix_of(vfs), out);
}
int vfs_get_last_error(sqlite3_vfs* vfs, int size, char* out) {
  return unix_of(vfs)->xGetLastError(unix_of(vfs), size, out);
}
int vfs_current_time_int64(sqlite3_vfs* vfs, sqlite3_int64* out) {
  return unix_of(vfs)->xCurrentTimeInt64(unix_of(vfs), out);
}
int vfs_set_system_call(sqlite3_vfs* vfs, const char* name, sqlite3_syscall_ptr call) {
  return unix_of(vfs)->xSetSystemCall(unix_of(vfs), name, call);
}
sqlite3_syscall_ptr vfs_get_system_call(sqlite3_vfs* vfs, const char* name) {
  return unix_of(vfs)->xGetSystemCall(unix_of(vfs), name);
}
const char* vfs_next_system_call(sqlite3_vfs* vfs, const char* name) {
  return unix_of(vfs)->xNextSystemCall(unix_of(vfs), name);
}

}  // namespace

FaultyVfs::FaultyVfs() : unix_(sqlite3_vfs_find("unix")) {
  if (unix_ == nullptr || unix_->iVersion < 3) throw std::runtime_error("no unix VFS, version 3");
  vfs_.iVersion = 3;
  vfs_.szOsFile = static_cast<int>(sizeof(FaultyFile)) + unix_->szOsFile;
  vfs_.mxPathname = unix_->mxPathname;
  vfs_.zName = kName;
  vfs_.pAppData = this;
  vfs_.xOpen = vfs_open;
  vfs_.xDelete = vfs_delete;
  vfs_.xAccess = vfs_access;
  vfs_.xFullPathname = vfs_full_pathname;
  vfs_.xDlOpen = vfs_dl_open;
  vfs_.xDlError = vfs_dl_error;
  vfs_.xDlSym = vfs_dl_sym;
  vfs_.xDlClose = vfs_dl_close;
  vfs_.xRandomness = vfs_randomness;
  vfs_.xSleep = vfs_sleep;
  vfs_.xCurrentTime = vfs_current_time;
  vfs_.xGetLastError = vfs_get_last_error;
  vfs_.xCurrentTimeInt64 = vfs_current_time_int64;
  vfs_.xSetSystemCall = vfs_set_system_call;
  vfs_.xGetSystemCall = vfs_get_system_call;
  vfs_.xNextSystemCall = vfs_next_system_call;
  if (sqlite3_vfs_register(&vfs_, 1) != SQLITE_OK) throw std::runtime_error("VFS not registered");
}

FaultyVfs::~FaultyVfs() {
  sqlite3_vfs_unregister(&vfs_);
}

void FaultyVfs::fail_from(FaultyCall call, int nth, int code) {
  reset_counts();
  armed_ = true;
  failing_ = call;
  nth_ = nth;
  code_ = code;
}

void FaultyVfs::clear() {
  armed_ = false;
}

void FaultyVfs::reset_counts() {
  writes_ = syncs_ = failed_ = 0;
}

int FaultyVfs::next(FaultyCall call) {
  const int seen = call == FaultyCall::write ? ++writes_ : ++syncs_;
  if (!armed_ || call != failing_ || seen < nth_) return SQLITE_OK;
  ++failed_;
  return code_;
}

}  // namespace reebdex::testing
