#include "storage/model_table.h"

namespace reebdex {
namespace {

constexpr const char* kSelectSummaries =
    "SELECT m.id, m.external_id, m.label, m.vertices, m.faces, m.genus, m.surface_area, "
    "m.content_hash, m.signature_version, m.created_at, "
    "(SELECT COUNT(*) FROM charts c WHERE c.model_id = m.id), "
    "(SELECT payload FROM payloads p WHERE p.model_id = m.id) FROM models m ";

// A stored payload's text parsed; one that does not parse reads as none here (the snapshot's
// load reports the model damaged for it).
SharedPayload payload_of(const SqliteStatement& row, int column) {
  if (row.column_is_null(column)) return nullptr;
  Result<SharedPayload> payload = parse_payload(row.column_text(column));
  return payload ? *payload : nullptr;
}

FoundModel read_summary(const SqliteStatement& row) {
  FoundModel found;
  found.row = row.column_int64(0);
  ModelSummary& s = found.summary;
  s.id = row.column_text(1);
  s.label = row.column_text(2);
  s.vertices = static_cast<int>(row.column_int64(3));
  s.faces = static_cast<int>(row.column_int64(4));
  s.genus = static_cast<int>(row.column_int64(5));
  s.surface_area = row.column_double(6);
  s.content_hash = row.column_text(7);
  s.signature_version = static_cast<int>(row.column_int64(8));
  s.created_at = row.column_text(9);
  s.charts = static_cast<int>(row.column_int64(10));
  s.payload = payload_of(row, 11);
  return found;
}

// Binds the columns a write sets, as ?2..?11, in the order of both kInsert and kUpdate.
void bind_written_columns(SqliteStatement& statement, const ModelRow& model) {
  const ModelSummary& s = model.summary;
  statement.bind_text(2, s.label)
      .bind_int64(3, s.vertices)
      .bind_int64(4, s.faces)
      .bind_int64(5, s.genus)
      .bind_double(6, s.surface_area)
      .bind_text(7, s.content_hash)
      .bind_int64(8, s.signature_version)
      .bind_text(9, model.mesh_format)
      .bind_int64(10, model.mesh_size)
      .bind_blob(11, model.compressed_mesh);
}

}  // namespace

Result<std::optional<FoundModel>> find_model(SqliteConnection& connection,
                                             std::int64_t collection_row, const std::string& id) {
  Result<SqliteStatement> select = connection.prepare(
      std::string(kSelectSummaries) + "WHERE m.collection_id = ?1 AND m.external_id = ?2");
  if (!select) return select.error();
  Result<bool> row = select->bind_int64(1, collection_row).bind_text(2, id).step();
  if (!row) return row.error();
  if (!*row) return std::optional<FoundModel>();
  return std::optional<FoundModel>(read_summary(*select));
}

Result<std::vector<ModelSummary>> model_page(SqliteConnection& connection,
                                             std::int64_t collection_row, std::int64_t offset,
                                             std::int64_t limit) {
  Result<SqliteStatement> select =
      connection.prepare(std::string(kSelectSummaries) +
                         "WHERE m.collection_id = ?1 ORDER BY m.external_id LIMIT ?2 OFFSET ?3");
  if (!select) return select.error();
  select->bind_int64(1, collection_row).bind_int64(2, limit).bind_int64(3, offset);
  std::vector<ModelSummary> page;
  for (;;) {
    Result<bool> row = select->step();
    if (!row) return row.error();
    if (!*row) return page;
    page.push_back(read_summary(*select).summary);
  }
}

Result<std::optional<std::string>> find_model_with_content(SqliteConnection& connection,
                                                           std::int64_t collection_row,
                                                           const std::string& content_hash) {
  // Served by the index models_by_content (schema version 6).
  Result<SqliteStatement> select = connection.prepare(
      "SELECT external_id FROM models WHERE collection_id = ?1 AND content_hash = ?2 "
      "ORDER BY external_id LIMIT 1");
  if (!select) return select.error();
  Result<bool> row = select->bind_int64(1, collection_row).bind_text(2, content_hash).step();
  if (!row) return row.error();
  if (!*row) return std::optional<std::string>();
  return std::optional<std::string>(select->column_text(0));
}

Result<std::vector<ModelContent>> model_contents(SqliteConnection& connection,
                                                 std::int64_t collection_row) {
  Result<SqliteStatement> select = connection.prepare(
      "SELECT m.id, m.external_id, m.content_hash, m.label, p.payload FROM models m "
      "LEFT JOIN payloads p ON p.model_id = m.id WHERE m.collection_id = ?1 "
      "ORDER BY m.external_id");
  if (!select) return select.error();
  select->bind_int64(1, collection_row);
  std::vector<ModelContent> contents;
  for (;;) {
    Result<bool> row = select->step();
    if (!row) return row.error();
    if (!*row) return contents;
    contents.push_back({select->column_int64(0), select->column_text(1), select->column_text(2),
                        select->column_text(3), payload_of(*select, 4)});
  }
}

Result<std::optional<CompressedMesh>> find_mesh(SqliteConnection& connection,
                                                std::int64_t collection_row,
                                                const std::string& id) {
  Result<SqliteStatement> select = connection.prepare(
      "SELECT mesh_format, label, mesh_size, mesh, content_hash FROM models "
      "WHERE collection_id = ?1 AND external_id = ?2");
  if (!select) return select.error();
  Result<bool> row = select->bind_int64(1, collection_row).bind_text(2, id).step();
  if (!row) return row.error();
  if (!*row) return std::optional<CompressedMesh>();
  CompressedMesh mesh{select->column_text(0), select->column_text(1), select->column_int64(2),
                      std::string(select->column_blob(3)), select->column_text(4)};
  return std::optional<CompressedMesh>(std::move(mesh));
}

Result<std::int64_t> insert_model(SqliteConnection& connection, std::int64_t collection_row,
                                  const ModelRow& model) {
  Result<SqliteStatement> insert = connection.prepare(
      "INSERT INTO models (collection_id, label, vertices, faces, genus, surface_area, "
      "content_hash, signature_version, mesh_format, mesh_size, mesh, external_id, created_at) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)");
  if (!insert) return insert.error();
  insert->bind_int64(1, collection_row);
  bind_written_columns(*insert, model);
  insert->bind_text(12, model.summary.id).bind_text(13, model.summary.created_at);
  Result<bool> done = insert->run();
  if (!done) return done.error();
  return connection.last_insert_rowid();
}

Result<bool> update_model(SqliteConnection& connection, std::int64_t model_row,
                          const ModelRow& model) {
  Result<SqliteStatement> update = connection.prepare(
      "UPDATE models SET label = ?2, vertices = ?3, faces = ?4, genus = ?5, surface_area = ?6, "
      "content_hash = ?7, signature_version = ?8, mesh_format = ?9, mesh_size = ?10, "
      "mesh = ?11 WHERE id = ?1");
  if (!update) return update.error();
  update->bind_int64(1, model_row);
  bind_written_columns(*update, model);
  return update->run();
}

Result<bool> update_model_analysis(SqliteConnection& connection, std::int64_t model_row,
                                   const RebuiltCharts& rebuilt) {
  Result<SqliteStatement> update = connection.prepare(
      "UPDATE models SET vertices = ?2, faces = ?3, genus = ?4, surface_area = ?5, "
      "signature_version = ?6 WHERE id = ?1");
  if (!update) return update.error();
  return update->bind_int64(1, model_row)
      .bind_int64(2, rebuilt.vertices)
      .bind_int64(3, rebuilt.faces)
      .bind_int64(4, rebuilt.genus)
      .bind_double(5, rebuilt.surface_area)
      .bind_int64(6, kSignatureVersion)
      .run();
}

Result<bool> delete_model_row(SqliteConnection& connection, std::int64_t model_row) {
  Result<SqliteStatement> remove = connection.prepare("DELETE FROM models WHERE id = ?1");
  if (!remove) return remove.error();
  return remove->bind_int64(1, model_row).run();
}

}  // namespace reebdex
