#include "storage/wal_replay_check.h"

#include <sqlite3.h>
#include <stdlib.h>

#include <filesystem>
#include <system_error>
#include <utility>

namespace reebdex {
namespace {

// The first column of each row of `sql`, joined with "; ".
Result<std::string> answer_of(sqlite3* db, const char* sql) {
  sqlite3_stmt* statement = nullptr;
  int code = sqlite3_prepare_v2(db, sql, -1, &statement, nullptr);
  std::string answer;
  while (code == SQLITE_OK || code == SQLITE_ROW) {
    code = sqlite3_step(statement);
    if (code == SQLITE_ROW && sqlite3_column_text(statement, 0))
      answer += (answer.empty() ? "" : "; ") +
                std::string(reinterpret_cast<const char*>(sqlite3_column_text(statement, 0)));
  }
  const std::string message = sqlite3_errmsg(db);
  sqlite3_finalize(statement);
  if (code != SQLITE_DONE) return make_error("storage_corrupt", message);
  return answer;
}

// Opens the copy (SQLite replays the WAL into it), checks it and folds the WAL in.
Result<bool> replay_and_check(const std::string& copy) {
  sqlite3* db = nullptr;
  int code = sqlite3_open_v2(copy.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr);
  Result<std::string> check = make_error("storage_error", "cannot open the copy");
  if (code == SQLITE_OK) check = answer_of(db, "PRAGMA integrity_check");
  if (check && *check == "ok")
    check = answer_of(db, "PRAGMA wal_checkpoint(TRUNCATE)");
  else if (check)
    check = make_error("storage_corrupt", "integrity_check: " + check->substr(0, 300));
  sqlite3_close_v2(db);
  if (!check) return check.error();
  return true;
}

}  // namespace

Result<ScratchFolder> ScratchFolder::make(const std::string& purpose) {
  std::error_code error;
  std::string pattern =
      (std::filesystem::temp_directory_path(error) / ("reebdex-" + purpose + "-XXXXXX")).string();
  if (!::mkdtemp(pattern.data()))
    return make_error("storage_error", "cannot make a scratch folder " + pattern);
  ScratchFolder folder;
  folder.path_ = pattern;
  return folder;
}

ScratchFolder::ScratchFolder(ScratchFolder&& other) noexcept
    : path_(std::exchange(other.path_, std::string())) {}

ScratchFolder& ScratchFolder::operator=(ScratchFolder&& other) noexcept {
  if (this != &other) {
    remove();
    path_ = std::exchange(other.path_, std::string());
  }
  return *this;
}

ScratchFolder::~ScratchFolder() {
  remove();
}

void ScratchFolder::remove() {
  std::error_code ignored;
  if (!path_.empty()) std::filesystem::remove_all(path_, ignored);
  path_.clear();
}

Error stale_wal(const std::string& path, const std::string& why, bool models_only) {
  // Every way out keeps the WAL's writes unless it says it drops them: the WAL may be this file's
  // own after all, and it holds every write since the last checkpoint.
  return make_error(
      "storage_stale_wal",
      path + "-wal does not belong to " + path + ": replaying it would damage the index (" + why +
          "). Neither file was changed. First keep both: copy " + path + " and " + path +
          "-wal elsewhere, together. If " + path +
          " was restored from a snapshot, restore it with 'reebdex restore SNAPSHOT "
          "--db " +
          path + "', which keeps the WAL beside the file it replaces (" + path +
          ".replaced-STAMP-wal); " +
          (models_only ? "if the WAL is this file's own (a crash), 'reebdex serve --accept-wal' "
                         "replays it and serves the models it damages as damaged; "
                       : "") +
          "moving " + path + "-wal away yourself drops the writes it holds");
}

Result<ReplayedCopy> replay_wal_on_copy(const std::string& path, IndexFileLock& lock) {
  Result<ScratchFolder> folder = ScratchFolder::make("wal-check");
  if (!folder) return folder.error();
  const std::string copy = folder->path() + "/index.db";
  Result<bool> copied = lock.copy_to(copy);
  if (!copied) return copied.error();
  std::error_code error;
  std::filesystem::copy_file(path + "-wal", copy + "-wal", error);
  if (error) return make_error("storage_error", "cannot copy " + path + "-wal: " + error.message());
  Result<bool> checked = replay_and_check(copy);
  if (!checked) {
    if (checked.error().code == "storage_corrupt") return stale_wal(path, checked.error().message);
    return checked.error();
  }
  return ReplayedCopy{std::move(*folder), copy};
}

}  // namespace reebdex
