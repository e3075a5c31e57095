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
  fs::copy_file(snapshot, copy, fs::copy_options::overwrite_existing, error);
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
    report.models += std::int64_t(c->models.size());
  }
  if (const std::int64_t damaged = damaged_models(*loaded); damaged > 0)
    return make_error("snapshot_damaged", snapshot + " has " + std::to_string(damaged) +
                                              " damaged models: restore another snapshot");
  index->reset();  // closes the copy: its WAL folded in and removed
  Result<bool> done = synced(copy, O_RDONLY);
  if (!done) return done.error();
  return report;
}

// Swaps the checked copy in: `db` and its sidecars hard-linked to `db`.replaced-STAMP (keeping
// SQLite's naming, so the pair can still be opened together), the copy renamed over `db` (one
// atomic step: `db` never goes missing), then the old sidecars unlinked. A kill between the last
// two leaves the old WAL beside the new file, which opening then judges (docs/storage.md,
// Opening).
Result<std::vector<std::string>> swap_in(const std::string& copy, const std::string& db) {
  std::string stamp = iso8601_utc_now();
  std::erase(stamp, ':');
  const std::string aside = db + ".replaced-" + stamp;
  std::vector<std::string> kept;
  std::error_code error;
  for (const std::string suffix : kFileAndSidecars) {
    if (!fs::exists(db + suffix, error)) continue;
    fs::create_hard_link(db + suffix, aside + suffix, error);
    if (error)
      return make_error("storage_error", "cannot keep " + db + suffix + " as " + aside + suffix +
                                             ": " + error.message() + "; nothing was changed");
    kept.push_back(db + suffix + " -> " + aside + suffix);
  }
  fs::rename(copy, db, error);
  if (error)
    return make_error("storage_error", "cannot move the restored copy to " + db + ": " +
                                           error.message() + "; nothing was changed");
  for (const std::string suffix : kFileAndSidecars)
    if (!suffix.empty()) fs::remove(db + suffix, error);
  Result<bool> done = synced(folder_of(db), O_RDONLY | O_DIRECTORY);
  if (!done) return done.error();
  return kept;
}

// A name beside `db` that nothing else has: the copy is made there, on the same file system.
Result<std::string> unique_copy_name(const std::string& db) {
  std::string name = db + ".restoring-XXXXXX";
  const int fd = ::mkstemp(name.data());
  if (fd < 0) return make_error("storage_error", "cannot create a file beside " + db);
  ::close(fd);
  return name;
}

// The mode of the file it replaces (a 0444 snapshot would make the index read-only).
void take_mode(const std::string& copy, const std::string& db) {
  std::error_code error;
  const fs::perms mode = fs::exists(db, error) ? fs::status(db, error).permissions()
                                               : fs::perms::owner_read | fs::perms::owner_write |
                                                     fs::perms::group_read | fs::perms::others_read;
  fs::permissions(copy, mode, error);
}

}  // namespace

Result<RestoreReport> restore_index(const std::string& snapshot, const std::string& given_db) {
  std::error_code error;
  if (!fs::is_regular_file(snapshot, error))
    return make_error("index_not_found", "no snapshot file at " + snapshot);
  // Through a link, SQLite opens (and keeps the WAL beside) the file linked to.
  const std::string db = fs::weakly_canonical(given_db, error).string();
  if (error)
    return make_error("storage_error", "cannot resolve " + given_db + ": " + error.message());
  if (fs::exists(db, error) && fs::equivalent(snapshot, db, error))
    return make_error("snapshot_is_index", snapshot + " is " + given_db + " itself");
  for (const std::string suffix : kFileAndSidecars)
    if (!suffix.empty() && fs::exists(snapshot + suffix, error))
      return make_error("snapshot_not_closed",
                        snapshot + suffix + " lies beside the snapshot: a snapshot is a closed " +
                            "file (POST /v1/snapshot, or a copy of a stopped daemon's file)");
  // Exclusive, and held until the new file is in place: no daemon opens the old one meanwhile,
  // nor another restore.
  std::optional<IndexFileLock> lock;
  if (fs::exists(db, error)) {
    Result<IndexFileLock> taken = IndexFileLock::take_exclusive(db);
    if (!taken)
      return make_error(taken.error().code,
                        "cannot restore while another process holds " + db +
                            " (stop the daemon first): " + taken.error().message);
    lock.emplace(std::move(*taken));
  }
  Result<std::string> copy = unique_copy_name(db);
  if (!copy) return copy.error();
  Result<RestoreReport> report = checked_copy(snapshot, *copy);
  Result<std::vector<std::string>> kept = std::vector<std::string>();
  if (report) take_mode(*copy, db);
  if (report) kept = swap_in(*copy, db);
  for (const std::string suffix : kFileAndSidecars) fs::remove(*copy + suffix, error);
  if (!report) return report.error();
  if (!kept) return kept.error();
  report->moved_aside = std::move(*kept);
  return report;
}

}  // namespace reebdex
