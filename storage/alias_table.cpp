#include "storage/alias_table.h"

#include "storage/utc_timestamp.h"

namespace reebdex {

Result<std::map<std::string, std::string>> all_aliases(SqliteConnection& connection) {
  Result<SqliteStatement> select = connection.prepare(
      "SELECT a.name, c.name FROM aliases a JOIN collections c ON c.id = a.collection_id");
  if (!select) return select.error();
  std::map<std::string, std::string> aliases;
  for (;;) {
    Result<bool> row = select->step();
    if (!row) return row.error();
    if (!*row) return aliases;
    aliases[select->column_text(0)] = select->column_text(1);
  }
}

Result<bool> write_alias(SqliteConnection& connection, const std::string& name,
                         std::int64_t collection_row) {
  Result<SqliteStatement> upsert = connection.prepare(
      "INSERT OR REPLACE INTO aliases (name, collection_id, updated_at) VALUES (?1, ?2, ?3)");
  if (!upsert) return upsert.error();
  return upsert->bind_text(1, name)
      .bind_int64(2, collection_row)
      .bind_text(3, iso8601_utc_now())
      .run();
}

Result<bool> delete_alias_row(SqliteConnection& connection, const std::string& name) {
  Result<SqliteStatement> remove = connection.prepare("DELETE FROM aliases WHERE name = ?1");
  if (!remove) return remove.error();
  Result<bool> done = remove->bind_text(1, name).run();
  if (!done) return done;
  return connection.changes() > 0;
}

}  // namespace reebdex
