#include "storage/index_restore.h"

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <system_error>

#include "storage/index_file_lock.h"
#include "storage/model_index.h"
#include "storage/snapshot_loading.h"
#include "storage/utc_timestamp.h"

namespace reebdex {
namespace {

namespace fs = std::filesystem;

// A database file ("") and the sidecars SQLite may keep beside it.
constexpr const char* kFileAndSidecars[] = {"", "-wal", "-shm", "-journal"};

Result<bool> synced(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    if (fd >= 0) ::close(fd);
    return make_error("storage_error", "cannot sync " + path);
  }
  ::close(fd);
  return true;
}

std::string folder_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

// The snapshot copied beside `db`, opened there as an index (older schemas are migrated on the
// copy, never on the snapshot) and checked whole.
Result<RestoreReport> checked_copy(const std::string& snapshot, const std::string& copy) {
  std::error_code error;
  fs::copy_file(snapshot, copy, error);
  if (error) return make_error("storage_error", "cannot copy " + snapshot + ": " + error.message());
  IndexOpenOptions existing;
  existing.create = false;
  Result<std::unique_ptr<ModelIndex>> index = ModelIndex::open(copy, existing);
  if (!index)
    return make_error(index.error().code,
                      snapshot + " cannot be restored: " + index.error().message);
  const auto loaded = (*index)->snapshot();
  RestoreReport report;
  for (const auto& c : loaded->collections) {
    ++report.collections;
    report.models += std::int64_t(c->ids.size());
  }
  if (const std::int64_t damaged = damaged_models(*loaded); damaged > 0)
    return make_error("snapshot_damaged", snapshot + " has " + std::to_string(damaged) +
                                              " damaged models: restore another snapshot");
  index->reset();  // closes the copy: its WAL folded in and removed
  Result<bool> done = synced(copy, O_RDONLY);
  if (!done) return done.error();
  return report;
}

// Moves `db` and its sidecars to `db`.replaced-STAMP (keeping SQLite's naming, so the pair can
// still be opened together).
Result<std::vector<std::string>> move_aside(const std::string& db) {
  std::string stamp = iso8601_utc_now();
  std::erase(stamp, ':');
  const std::string aside = db + ".replaced-" + stamp;
  std::vector<std::string> moved;
  std::error_code error;
  for (const std::string suffix : kFileAndSidecars) {
    if (!fs::exists(db + suffix, error)) continue;
    fs::rename(db + suffix, aside + suffix, error);
    if (error)
      return make_error("storage_error",
                        "cannot move " + db + suffix + " aside: " + error.message());
    moved.push_back(db + suffix + " -> " + aside + suffix);
  }
  return moved;
}

}  // namespace

Result<RestoreReport> restore_index(const std::string& snapshot, const std::string& db) {
  std::error_code error;
  if (!fs::is_regular_file(snapshot, error))
    return make_error("index_not_found", "no snapshot file at " + snapshot);
  for (const std::string suffix : kFileAndSidecars)
    if (!suffix.empty() && fs::exists(snapshot + suffix, error))
      return make_error("storage_error", snapshot + suffix + " lies beside the snapshot: a " +
                                             "snapshot is a closed file (POST /v1/snapshot, or a "
                                             "copy of a stopped daemon's file)");
  // Held until the new file is in place: no daemon starts on the old one meanwhile.
  std::optional<IndexFileLock> lock;
  if (fs::exists(db, error)) {
    Result<IndexFileLock> taken = IndexFileLock::take_shared(db);
    if (!taken)
      return make_error(taken.error().code,
                        "cannot restore while another process holds " + db +
                            " (stop the daemon first): " + taken.error().message);
    lock.emplace(std::move(*taken));
  }
  const std::string copy = db + ".restoring";
  for (const std::string suffix : kFileAndSidecars) fs::remove(copy + suffix, error);
  Result<RestoreReport> report = checked_copy(snapshot, copy);
  if (!report) {
    fs::remove(copy, error);
    return report.error();
  }
  Result<std::vector<std::string>> moved = move_aside(db);
  if (!moved) return moved.error();
  fs::rename(copy, db, error);
  if (error)
    return make_error("storage_error", "cannot move the restored copy to " + db + ": " +
                                           error.message() + " (it is at " + copy + ")");
  Result<bool> done = synced(folder_of(db), O_RDONLY | O_DIRECTORY);
  if (!done) return done.error();
  report->moved_aside = std::move(*moved);
  return report;
}

}  // namespace reebdex
