#include "storage/thumbnail_table.h"

#include "storage/sqlite_statement.h"

namespace reebdex {

Result<bool> write_thumbnail(SqliteConnection& connection, std::int64_t model_row,
                             std::string_view png) {
  Result<SqliteStatement> statement =
      png.empty() ? connection.prepare("DELETE FROM thumbnails WHERE model_id = ?1")
                  : connection.prepare(
                        "INSERT INTO thumbnails (model_id, png) VALUES (?1, ?2) "
                        "ON CONFLICT (model_id) DO UPDATE SET png = excluded.png");
  if (!statement) return statement.error();
  statement->bind_int64(1, model_row);
  if (!png.empty()) statement->bind_blob(2, png);
  return statement->run();
}

Result<std::optional<std::string>> find_thumbnail(SqliteConnection& connection,
                                                  std::int64_t collection_row,
                                                  const std::string& id, bool* model_found) {
  Result<SqliteStatement> select = connection.prepare(
      "SELECT t.png FROM models m LEFT JOIN thumbnails t ON t.model_id = m.id "
      "WHERE m.collection_id = ?1 AND m.external_id = ?2");
  if (!select) return select.error();
  Result<bool> row = select->bind_int64(1, collection_row).bind_text(2, id).step();
  if (!row) return row.error();
  if (model_found) *model_found = *row;
  if (!*row || select->column_is_null(0)) return std::optional<std::string>();
  return std::optional<std::string>(std::string(select->column_blob(0)));
}

}  // namespace reebdex
