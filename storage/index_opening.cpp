#include "storage/index_opening.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "storage/index_connection.h"
#include "storage/index_file_identity.h"
#include "storage/schema_migrations.h"

namespace reebdex {
namespace {

namespace fs = std::filesystem;

std::uintmax_t size_of(const std::string& path) {
  std::error_code error;
  const std::uintmax_t size = fs::file_size(path, error);
  return error ? 0 : size;
}

// Why a writer could not work on the file (SQLite also creates PATH-wal in its folder), or "".
std::string why_unwritable(const std::string& path) {
  const auto why = [](const std::string& what) -> std::string {
    if (errno == EROFS) return "the file system is read-only";
    return what + " is not writable (" + std::strerror(errno) + ")";
  };
  if (::access(path.c_str(), W_OK) != 0) return why("the file");
  const fs::path parent = fs::path(path).parent_path();
  const fs::path folder = parent.empty() ? fs::path(".") : parent;
  if (::access(folder.c_str(), W_OK) != 0) return why("its folder");
  return "";
}

// The identity of a private copy (read with plain file calls: nothing else has it open).
Result<IndexFileIdentity> identity_of_copy(const std::string& copy) {
  std::ifstream in(copy, std::ios::binary);
  std::string start(100, '\0');
  in.read(start.data(), 100);
  start.resize(std::size_t(in.gcount()));
  return identify_index_file(copy, start);
}

Error outdated(const std::string& path, int version) {
  return make_error("storage_outdated",
                    path + " has schema version " + std::to_string(version) +
                        " and this reebdex "
                        "writes version " +
                        std::to_string(latest_schema_version()) +
                        "; a command that only reads never converts a file: open it once with "
                        "'reebdex serve' or 'reebdex reindex', which upgrade it");
}

// The damage of the replay that the file alone has not (as many lost rows, the same models):
// what the WAL brings in.
std::vector<std::string> brought_in(const ModelDamage& replayed, const ModelDamage& alone) {
  std::vector<std::string> named;
  for (const auto& [what, count] : replayed) {
    const auto there = alone.find(what);
    if (there == alone.end() || there->second < count) named.push_back(what);
  }
  return named;
}

// A file that is damaged with or without its WAL: the WAL is not to blame, and moving it away,
// as storage_stale_wal advises, would lose its writes for nothing.
Error damaged_itself(const std::string& path, const std::string& why) {
  return make_error("storage_corrupt",
                    path + " is damaged itself, with or without its WAL (" + why +
                        "); neither file was changed: restore a snapshot, and keep " + path +
                        "-wal, which holds the writes since the last checkpoint");
}

// Whether the replayed copy's damage is the WAL's. Damage the file has without its WAL is its
// own, served as documented (Damage); a file that cannot be loaded without its WAL at this
// schema (a crash in the middle of a checkpoint copies some of the WAL's pages, not all) needs
// it, so the replay's damage is taken for the file's too. Only damage the WAL adds to a file
// that is whole without it, or a copy that cannot be loaded where the file alone can, is stale.
std::optional<Error> judge_replay(const std::string& path, SqliteConnection& copy,
                                  int alone_version, const ReplayCheck& check_replay) {
  Result<ModelDamage> replayed = check_replay(copy);
  if (replayed && replayed->empty()) return std::nullopt;
  if (alone_version != latest_schema_version())  // nothing to compare with: the WAL's doing
    return replayed ? stale_wal(path, std::to_string(replayed->size()) + " damaged models after it",
                                true)
                    : stale_wal(path, replayed.error().message);
  Result<SqliteConnection> file = SqliteConnection::open_immutable(path);
  Result<ModelDamage> alone = file ? check_replay(*file) : Result<ModelDamage>(file.error());
  if (!replayed && !alone) return damaged_itself(path, replayed.error().message);
  if (!replayed) return stale_wal(path, replayed.error().message);
  if (!alone) return std::nullopt;
  const std::vector<std::string> named = brought_in(*replayed, *alone);
  if (named.empty()) return std::nullopt;
  std::string first;
  for (std::size_t i = 0; i < std::min<std::size_t>(named.size(), 5); ++i)
    first += (i ? ", " : "") + named[i];
  return stale_wal(
      path,
      std::to_string(named.size()) + " models would be damaged that are whole without it: " + first,
      true);
}

// The replayed copy must come out an index as whole as a file is opened: same checks.
Result<IndexFileIdentity> check_replayed(const std::string& path, const ReplayedCopy& copy,
                                         int alone_version, const ReplayCheck& check_replay) {
  Result<IndexFileIdentity> identity = identity_of_copy(copy.path);
  if (!identity) return stale_wal(path, identity.error().message);
  if (auto refused = refusal_of(*identity, path)) return stale_wal(path, refused->message);
  if (identity->schema_version == latest_schema_version() && check_replay) {
    Result<SqliteConnection> connection = SqliteConnection::open_immutable(copy.path);
    if (!connection) return stale_wal(path, connection.error().message);
    if (auto refused = judge_replay(path, *connection, alone_version, check_replay))
      return *refused;
  }
  return identity;
}

// A replay that fails because the file itself is damaged is not the WAL's fault. The same check
// as the replay's (integrity_check: an index out of step with its table, which quick_check does
// not look for, fails the replay as much as the file); only on this path of refusal.
Error blamed(const std::string& path, Error error) {
  if (error.code != "storage_stale_wal") return error;
  Result<SqliteConnection> alone = SqliteConnection::open_immutable(path);
  Result<std::string> check =
      alone ? alone->query_text("PRAGMA integrity_check") : Result<std::string>(alone.error());
  if (check && *check == "ok") return error;
  return damaged_itself(
      path, check ? "integrity_check: " + check->substr(0, 300) : check.error().message);
}

// The inode the path names now (0: none), to tell a file replaced meanwhile.
ino_t inode_of(const std::string& path) {
  struct stat status {};
  return ::stat(path.c_str(), &status) == 0 ? status.st_ino : 0;
}

// The writer connection on the accepted file. The shared lock is given up for the writer's own;
// a file replaced in between (a restore) is refused rather than opened unchecked. A file of an
// older schema must pass quick_check before its migration writes to it.
Result<OpenedIndexFile> open_writer(const std::string& path, int version,
                                    std::optional<IndexFileLock>& lock) {
  const ino_t checked = inode_of(path);
  lock.reset();
  Result<SqliteConnection> writer = open_index_connection(path);
  if (!writer) return writer.error();
  if (inode_of(path) != checked)
    return make_error("storage_busy", path + " was replaced while it was being opened; try again");
  if (version != 0 && version < latest_schema_version()) {
    Result<std::string> check = writer->query_text("PRAGMA quick_check");
    if (!check) return check.error();
    if (*check != "ok")
      return make_error("storage_corrupt",
                        path + " is damaged (quick_check: " + check->substr(0, 300) +
                            "); it was not converted: restore a snapshot");
  }
  return OpenedIndexFile{std::move(*writer), false, "", std::nullopt, std::nullopt};
}

}  // namespace

Result<OpenedIndexFile> open_index_file(const std::string& given, const IndexOpenOptions& options,
                                        const ReplayCheck& check_replay) {
  std::error_code error;
  // Through a link, SQLite opens the file linked to and keeps its WAL beside that file.
  const std::string path = fs::exists(given, error) ? fs::canonical(given, error).string() : given;
  if (error) return make_error("storage_error", "cannot resolve " + given + ": " + error.message());
  const bool exists = fs::exists(path, error);
  const bool wal = size_of(path + "-wal") > 0;
  if (!exists) {
    if (wal) return stale_wal(path, "there is no index file beside it");
    if (!options.create || options.read_only)
      return make_error("index_not_found", "no index at " + path);
    Result<SqliteConnection> created = open_index_connection(path);
    if (!created) return created.error();
    return OpenedIndexFile{std::move(*created), false, "", std::nullopt, std::nullopt};
  }
  Result<IndexFileLock> taken = IndexFileLock::take_shared(path);
  if (!taken) return taken.error();
  std::optional<IndexFileLock> lock(std::move(*taken));
  Result<std::string> start = lock->read_start(100);
  if (!start) return start.error();
  Result<IndexFileIdentity> identity = identify_index_file(path, *start);
  if (!identity) return identity.error();
  if (auto refused = refusal_of(*identity, path)) return *refused;
  std::optional<ReplayedCopy> replayed;
  if (wal) {
    Result<ReplayedCopy> copy = replay_wal_on_copy(path, *lock);
    if (!copy) return blamed(path, copy.error());
    identity = check_replayed(path, *copy, identity->schema_version,
                              options.accept_wal ? ReplayCheck() : check_replay);
    if (!identity) return blamed(path, identity.error());
    replayed = std::move(*copy);
  }
  const std::string unwritable = why_unwritable(path);
  const bool read_only =
      options.read_only || (!unwritable.empty() && options.read_only_if_unwritable);
  if (!read_only && !unwritable.empty())
    return make_error("read_only", path + " cannot be written: " + unwritable);
  if (!read_only) return open_writer(path, identity->schema_version, lock);
  if (identity->kind == IndexFileKind::empty)
    return make_error("index_not_found", path + " is an empty file, not an index");
  if (identity->schema_version != latest_schema_version())
    return outdated(path, identity->schema_version);
  Result<SqliteConnection> reader =
      SqliteConnection::open_immutable(replayed ? replayed->path : path);
  if (!reader) return reader.error();
  return OpenedIndexFile{std::move(*reader), true, unwritable, std::move(*lock),
                         std::move(replayed)};
}

}  // namespace reebdex
