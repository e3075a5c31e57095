#include "storage/index_generation.h"

#include "storage/sqlite_statement.h"

namespace reebdex {

Result<std::int64_t> index_generation(SqliteConnection& connection) {
  Result<SqliteStatement> select =
      connection.prepare("SELECT value FROM index_generation WHERE id = 1");
  if (!select) return select.error();
  Result<bool> row = select->step();
  if (!row) return row.error();
  if (!*row) return make_error("storage_corrupt", "the index has no generation");
  return select->column_int64(0);
}

}  // namespace reebdex
