#include "support/index_audit.h"

#include <sqlite3.h>

#include <filesystem>
#include <functional>

namespace reebdex::testing {
namespace {

namespace fs = std::filesystem;

// Every row of `sql`, given to `row`; false (and `error` set) if SQLite failed.
bool each_row(sqlite3* db, const char* sql, const std::function<void(sqlite3_stmt*)>& row,
              std::string& error) {
  sqlite3_stmt* statement = nullptr;
  int code = sqlite3_prepare_v2(db, sql, -1, &statement, nullptr);
  while (code == SQLITE_OK && (code = sqlite3_step(statement)) == SQLITE_ROW) {
    row(statement);
    code = SQLITE_OK;
  }
  sqlite3_finalize(statement);
  if (code == SQLITE_DONE || code == SQLITE_OK) return true;
  error = std::string(sql) + ": " + sqlite3_errmsg(db);
  return false;
}

std::string text(sqlite3_stmt* statement, int column) {
  const unsigned char* value = sqlite3_column_text(statement, column);
  return value ? reinterpret_cast<const char*>(value) : "";
}

// Why a model row is not whole, or "" if it is.
std::string model_defect(sqlite3_stmt* row) {
  if (sqlite3_column_type(row, 0) == SQLITE_NULL) return "its collection does not exist";
  const sqlite3_int64 charts = sqlite3_column_int64(row, 2);
  if (charts == 0) return "no chart rows";
  if (sqlite3_column_int64(row, 3) != charts - 1) return "chart rows missing (not 0..n-1)";
  if (sqlite3_column_int64(row, 4) <= 0) return "no mesh BLOB";
  if (sqlite3_column_int64(row, 5) <= 0) return "mesh_size not positive";
  return "";
}

const char* const kModels =
    "SELECT c.name, m.external_id, "
    "(SELECT COUNT(*) FROM charts h WHERE h.model_id = m.id), "
    "(SELECT MAX(chart_index) FROM charts h WHERE h.model_id = m.id), "
    "COALESCE(length(m.mesh), 0), m.mesh_size "
    "FROM models m LEFT JOIN collections c ON c.id = m.collection_id";
const char* const kOrphanCharts =
    "SELECT DISTINCT model_id FROM charts WHERE model_id NOT IN (SELECT id FROM models)";

void read_models(sqlite3* db, IndexAudit& audit) {
  if (!each_row(
          db, kModels,
          [&](sqlite3_stmt* row) {
            const std::string collection = text(row, 0), id = text(row, 1);
            const std::string key = collection + "/" + id;
            audit.models[collection].insert(id);
            audit.charts[key] = static_cast<int>(sqlite3_column_int64(row, 2));
            if (std::string defect = model_defect(row); !defect.empty())
              audit.half_written.push_back(key + ": " + defect);
          },
          audit.error))
    return;
  each_row(
      db, kOrphanCharts,
      [&](sqlite3_stmt* row) {
        audit.half_written.push_back("charts of model row " + text(row, 0) +
                                     ": the model row does not exist");
      },
      audit.error);
}

void audit_open_file(sqlite3* db, IndexAudit& audit) {
  if (!each_row(
          db, "PRAGMA integrity_check",
          [&](sqlite3_stmt* row) {
            if (!audit.integrity.empty()) audit.integrity += "\n";
            audit.integrity += text(row, 0);
          },
          audit.error))
    return;
  if (!each_row(
          db, "PRAGMA foreign_key_check", [&](sqlite3_stmt*) { ++audit.foreign_key_problems; },
          audit.error))
    return;
  read_models(db, audit);
}

void remove_copy(const std::string& scratch) {
  std::error_code ignored;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(scratch + suffix, ignored);
}

}  // namespace

IndexAudit audit_index_file(const std::string& path, const std::string& scratch) {
  IndexAudit audit;
  remove_copy(scratch);
  std::error_code error;
  for (const char* suffix : {"", "-wal"}) {
    if (!fs::exists(path + suffix)) continue;
    fs::copy_file(path + suffix, scratch + suffix, error);
    if (error) audit.error = "copying " + path + suffix + ": " + error.message();
  }
  sqlite3* db = nullptr;
  if (audit.error.empty() &&
      sqlite3_open_v2(scratch.c_str(), &db, SQLITE_OPEN_READWRITE, "unix") != SQLITE_OK)
    audit.error = "opening " + scratch + ": " + sqlite3_errmsg(db);
  if (audit.error.empty()) audit_open_file(db, audit);
  sqlite3_close(db);
  remove_copy(scratch);
  return audit;
}

}  // namespace reebdex::testing
