#include "storage/model_check_table.h"

#include "storage/model_check.h"
#include "storage/model_rows.h"

namespace reebdex {

Result<bool> write_model_check(SqliteConnection& connection, std::int64_t model_row,
                               std::int64_t collection_row, std::uint32_t checksum) {
  Result<SqliteStatement> upsert = connection.prepare(
      "INSERT OR REPLACE INTO model_checks (model_id, collection_id, checksum) "
      "VALUES (?1, ?2, ?3)");
  if (!upsert) return upsert.error();
  return upsert->bind_int64(1, model_row)
      .bind_int64(2, collection_row)
      .bind_int64(3, std::int64_t(checksum))
      .run();
}

Result<std::map<std::int64_t, std::int64_t>> lost_models(SqliteConnection& connection) {
  Result<SqliteStatement> select = connection.prepare(
      "SELECT collection_id, count(*) FROM model_checks "
      "WHERE model_id NOT IN (SELECT id FROM models) GROUP BY collection_id");
  if (!select) return select.error();
  std::map<std::int64_t, std::int64_t> lost;
  for (;;) {
    Result<bool> row = select->step();
    if (!row) return row.error();
    if (!*row) return lost;
    lost[select->column_int64(0)] = select->column_int64(1);
  }
}

Result<bool> forget_collection_checks(SqliteConnection& connection, std::int64_t collection_row) {
  Result<SqliteStatement> remove =
      connection.prepare("DELETE FROM model_checks WHERE collection_id = ?1");
  if (!remove) return remove.error();
  return remove->bind_int64(1, collection_row).run();
}

Result<bool> fill_model_checks(SqliteConnection& connection, RigidTermsTable rigid_terms) {
  Result<SqliteStatement> models = connection.prepare(
      "SELECT id, collection_id, external_id, label FROM models "
      "WHERE id NOT IN (SELECT model_id FROM model_checks)");
  if (!models) return models.error();
  Result<ChartReader> charts = ChartReader::prepare(connection);
  if (!charts) return charts.error();
  Result<SpectrumReader> spectra = SpectrumReader::prepare(connection);
  if (!spectra) return spectra.error();
  std::optional<RigidTermsReader> rigid;
  if (rigid_terms == RigidTermsTable::present) {
    Result<RigidTermsReader> reader = RigidTermsReader::prepare(connection);
    if (!reader) return reader.error();
    rigid.emplace(std::move(*reader));
  }
  for (;;) {
    Result<bool> row = models->step();
    if (!row) return row.error();
    if (!*row) return true;
    const std::int64_t model_row = models->column_int64(0);
    Result<ModelRows> rows =
        read_model_rows(*charts, *spectra, rigid ? &*rigid : nullptr, model_row);
    if (!rows) return rows.error();
    if (rows->damage) continue;  // no checksum: it loads as damaged
    Result<bool> written = write_model_check(
        connection, model_row, models->column_int64(1),
        model_checksum(models->column_int64(1), models->column_text(2), models->column_text(3),
                       rows->charts, rows->spectrum, rows->rigid));
    if (!written) return written;
  }
}

}  // namespace reebdex
