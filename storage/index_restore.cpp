#include "storage/index_restore.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>
#include <system_error>

#include "storage/index_file_lock.h"
#include "storage/model_index.h"
#include "storage/sidecar_name.h"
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

// `db`'s folder and the stem of the names made beside it (storage/sidecar_name.h).
std::string beside(const std::string& db) {
  return (fs::path(folder_of(db)) / sidecar_stem(fs::path(db).filename().string())).string();
}

// The snapshot copied beside `db`, opened there as an index (older schemas are migrated on the
// copy, never on the snapshot) and checked whole.
Result<RestoreReport> checked_copy(const std::string& snapshot, const std::string& copy) {
  std::error_code error;
  fs::copy_file(snapshot, copy, fs::copy_options::overwrite_existing, error);
  if (error) return make_error("storage_error", "cannot copy " + snapshot + ": " + error.message());
  // The whole file, indexes against their tables too (a stale page of the models' unique index
  // hides models that quick_check and a load never miss): an opening would mend such an index,
  // a snapshot that needs mending is not restored.
  Result<SqliteConnection> raw = SqliteConnection::open_immutable(copy);
  Result<std::string> integrity =
      raw ? raw->query_text("PRAGMA integrity_check") : Result<std::string>(raw.error());
  if (!integrity || *integrity != "ok")
    return make_error("snapshot_damaged",
                      snapshot + " is damaged (integrity_check: " +
                          (integrity ? integrity->substr(0, 300) : integrity.error().message) +
                          "): restore another snapshot");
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

// `db`.replaced-STAMP, or -STAMP-2, -3, ...: a name none of whose sidecars exists either (two
// restores in one second are no reason to refuse the second).
Result<std::string> aside_name(const std::string& db) {
  std::string stamp = iso8601_utc_now();
  std::erase(stamp, ':');
  const std::string base = beside(db) + ".replaced-" + stamp;
  std::error_code error;
  for (int n = 1; n <= 1000; ++n) {
    const std::string name = n == 1 ? base : base + "-" + std::to_string(n);
    bool taken = false;
    for (const std::string suffix : kFileAndSidecars)
      taken = taken || fs::exists(fs::symlink_status(name + suffix, error));
    if (!taken) return name;
  }
  return make_error("storage_error", "no free name " + base + "-N for the file replaced");
}

// Swaps the checked copy in: `db` and its sidecars hard-linked to `db`.replaced-STAMP (keeping
// SQLite's naming, so the pair can still be opened together), the copy renamed over `db` (one
// atomic step: `db` never goes missing), then the old sidecars unlinked. A kill between the last
// two leaves the old WAL beside the new file, which opening then judges (docs/storage.md,
// Opening).
Result<std::vector<std::string>> swap_in(const std::string& copy, const std::string& db) {
  Result<std::string> found = aside_name(db);
  if (!found) return found.error();
  const std::string& aside = *found;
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
  std::string name = beside(db) + ".restoring-XXXXXX";
  const int fd = ::mkstemp(name.data());
  if (fd < 0) return make_error("storage_error", "cannot create a file beside " + db);
  ::close(fd);
  return name;
}

// The owner and group of the file it replaces: a restore run as root over a service user's index
// must leave it that user's, or its daemon, started again as that user, serves it read-only.
Result<bool> take_owner(const std::string& copy, const std::string& db) {
  struct stat wanted {};
  if (::stat(db.c_str(), &wanted) != 0) return true;  // a new index: the restorer's
  const int fd = ::open(copy.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  struct stat now {};
  bool kept = fd >= 0 && ::fstat(fd, &now) == 0;
  if (kept && (now.st_uid != wanted.st_uid || now.st_gid != wanted.st_gid))
    kept = ::fchown(fd, wanted.st_uid, wanted.st_gid) == 0;
  const int why = errno;
  if (fd >= 0) ::close(fd);
  if (!kept)
    return make_error("storage_error",
                      "cannot give the restored file the owner and group of " + db + " (" +
                          std::to_string(wanted.st_uid) + ":" + std::to_string(wanted.st_gid) +
                          "): " + std::strerror(why) +
                          "; run the restore as root or as that owner; nothing was changed");
  return true;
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
  if (report) {
    Result<bool> owned = take_owner(*copy, db);
    if (owned) take_mode(*copy, db);
    kept = owned ? swap_in(*copy, db) : Result<std::vector<std::string>>(owned.error());
  }
  for (const std::string suffix : kFileAndSidecars) fs::remove(*copy + suffix, error);
  if (!report) return report.error();
  if (!kept) return kept.error();
  report->moved_aside = std::move(*kept);
  return report;
}

}  // namespace reebdex
