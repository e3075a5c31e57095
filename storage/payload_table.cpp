#include "storage/payload_table.h"

#include "storage/sqlite_statement.h"

namespace reebdex {

Result<bool> write_payload(SqliteConnection& connection, std::int64_t model_row,
                           const SharedPayload& payload) {
  Result<SqliteStatement> statement =
      payload ? connection.prepare(
                    "INSERT INTO payloads (model_id, payload) VALUES (?1, ?2) "
                    "ON CONFLICT (model_id) DO UPDATE SET payload = excluded.payload")
              : connection.prepare("DELETE FROM payloads WHERE model_id = ?1");
  if (!statement) return statement.error();
  statement->bind_int64(1, model_row);
  if (payload) statement->bind_text(2, payload->json);
  return statement->run();
}

Result<SharedPayload> read_payload(SqliteConnection& connection, std::int64_t model_row) {
  Result<SqliteStatement> select =
      connection.prepare("SELECT payload FROM payloads WHERE model_id = ?1");
  if (!select) return select.error();
  Result<bool> row = select->bind_int64(1, model_row).step();
  if (!row) return row.error();
  if (!*row) return SharedPayload();
  Result<SharedPayload> payload = parse_payload(select->column_text(0));
  if (!payload)
    return make_error("model_damaged", "model row " + std::to_string(model_row) +
                                           " has a damaged payload: " + payload.error().message);
  return payload;
}

}  // namespace reebdex
