#include "storage/index_file_identity.h"

#include <sqlite3.h>

#include <set>

#include "storage/schema_migrations.h"
#include "storage/sqlite_connection.h"

namespace reebdex {
namespace {

constexpr char kSqliteMagic[] = "SQLite format 3";  // 16 bytes with its NUL

std::uint32_t big_endian_at(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

// The names of the file's tables, through an immutable read-only connection.
Result<std::set<std::string>> table_names(const std::string& path) {
  sqlite3* db = nullptr;
  const std::string uri = sqlite_file_uri(path, "mode=ro&immutable=1");
  int code = sqlite3_open_v2(uri.c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
  std::set<std::string> names;
  sqlite3_stmt* statement = nullptr;
  if (code == SQLITE_OK)
    code = sqlite3_prepare_v2(db, "SELECT name FROM sqlite_master WHERE type = 'table'", -1,
                              &statement, nullptr);
  while (code == SQLITE_OK || code == SQLITE_ROW) {
    code = sqlite3_step(statement);
    if (code == SQLITE_ROW)
      names.insert(reinterpret_cast<const char*>(sqlite3_column_text(statement, 0)));
  }
  const std::string message = db ? sqlite3_errmsg(db) : "out of memory";
  sqlite3_finalize(statement);
  sqlite3_close_v2(db);
  if (code != SQLITE_DONE)
    return make_error("storage_corrupt", "cannot read the tables of " + path + ": " + message);
  return names;
}

std::string listed(const std::set<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

}  // namespace

Result<IndexFileIdentity> identify_index_file(const std::string& path, const std::string& start) {
  IndexFileIdentity identity;
  if (start.empty()) return identity;  // an empty file: a new index
  if (start.size() < 100 || start.compare(0, 16, std::string(kSqliteMagic, 16)) != 0) {
    identity.kind = IndexFileKind::not_sqlite;
    identity.detail = "it does not start with SQLite's header";
    return identity;
  }
  identity.schema_version = int(big_endian_at(start, 60));
  const std::uint32_t application = big_endian_at(start, 68);
  if (application != 0 && application != kReebdexApplicationId) {
    identity.kind = IndexFileKind::foreign;
    identity.detail = "its application id is " + std::to_string(application);
    return identity;
  }
  if (identity.schema_version > latest_schema_version() || identity.schema_version < 0) {
    identity.kind = IndexFileKind::newer_reebdex;
    identity.detail = "it has schema version " + std::to_string(identity.schema_version) +
                      ", this reebdex knows up to " + std::to_string(latest_schema_version());
    return identity;
  }
  if (application == kReebdexApplicationId) {
    identity.kind = IndexFileKind::reebdex;
    return identity;
  }
  // Unmarked: an empty database, an index of before the mark, or another program's tables.
  Result<std::set<std::string>> tables = table_names(path);
  if (!tables) return tables.error();
  if (tables->empty() && identity.schema_version == 0) return identity;
  const bool ours = tables->count("collections") && tables->count("models") &&
                    tables->count("charts") && identity.schema_version >= 1;
  identity.kind = ours ? IndexFileKind::unmarked_reebdex : IndexFileKind::foreign;
  if (!ours)
    identity.detail = "it holds the tables " + listed(*tables) + " (user_version " +
                      std::to_string(identity.schema_version) + ")";
  return identity;
}

std::optional<Error> refusal_of(const IndexFileIdentity& identity, const std::string& path) {
  switch (identity.kind) {
    case IndexFileKind::foreign:
      return make_error("storage_foreign", path + " is another program's SQLite database (" +
                                               identity.detail + "); reebdex leaves it as it is");
    case IndexFileKind::not_sqlite:
      return make_error("storage_corrupt", path + " is not a reebdex index (" + identity.detail +
                                               "); reebdex leaves it as it is");
    case IndexFileKind::newer_reebdex:
      return make_error("storage_corrupt",
                        path + " is not an index this reebdex can read (" + identity.detail +
                            ": written by a newer reebdex?); it is left as it is");
    default:
      return std::nullopt;
  }
}

}  // namespace reebdex
