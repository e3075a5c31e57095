#include "storage/collection_table.h"

#include "storage/not_found_errors.h"
#include "storage/settings_table.h"

namespace reebdex {
namespace {

constexpr const char* kSelectCollections =
    "SELECT c.id, c.name, c.created_at, "
    "(SELECT COUNT(*) FROM models m WHERE m.collection_id = c.id), c.settings_generation, "
    "COALESCE(c.uid, '') "
    "FROM collections c ";
constexpr const char* kSelectUncounted =
    "SELECT c.id, c.name, c.created_at, 0, c.settings_generation, COALESCE(c.uid, '') "
    "FROM collections c ";

CollectionRow read_collection(const SqliteStatement& row) {
  CollectionRow collection;
  collection.row = row.column_int64(0);
  collection.info.name = row.column_text(1);
  collection.info.created_at = row.column_text(2);
  collection.info.models = row.column_int64(3);
  collection.info.settings_generation = row.column_int64(4);
  collection.info.uid = row.column_text(5);
  return collection;
}

Result<CollectionRow> with_settings(SqliteConnection& connection, CollectionRow row) {
  Result<CollectionSettings> settings = read_settings(connection, row.row);
  if (!settings) {
    return make_error(settings.error().code,
                      "collection " + row.info.name + ": " + settings.error().message);
  }
  row.info.settings = std::move(*settings);
  return row;
}

}  // namespace

Result<std::optional<CollectionRow>> find_collection(SqliteConnection& connection,
                                                     const std::string& name, ModelCount count) {
  Result<SqliteStatement> select = connection.prepare(
      std::string(count == ModelCount::counted ? kSelectCollections : kSelectUncounted) +
      "WHERE c.name = ?1");
  if (!select) return select.error();
  Result<bool> row = select->bind_text(1, name).step();
  if (!row) return row.error();
  if (!*row) return std::optional<CollectionRow>();
  Result<CollectionRow> found = with_settings(connection, read_collection(*select));
  if (!found) return found.error();
  return std::optional<CollectionRow>(std::move(*found));
}

Result<CollectionRow> existing_collection(SqliteConnection& connection, const std::string& name,
                                          ModelCount count) {
  Result<std::optional<CollectionRow>> found = find_collection(connection, name, count);
  if (!found) return found.error();
  if (!*found) return collection_not_found(name);
  return **found;
}

Result<std::vector<CollectionRow>> all_collections(SqliteConnection& connection) {
  Result<SqliteStatement> select =
      connection.prepare(std::string(kSelectCollections) + "ORDER BY c.name");
  if (!select) return select.error();
  std::vector<CollectionRow> collections;
  for (;;) {
    Result<bool> row = select->step();
    if (!row) return row.error();
    if (!*row) break;
    collections.push_back(read_collection(*select));
  }
  for (CollectionRow& c : collections) {
    Result<CollectionRow> found = with_settings(connection, std::move(c));
    if (!found) return found.error();
    c = std::move(*found);
  }
  return collections;
}

Result<CollectionRow> insert_collection(SqliteConnection& connection, const std::string& name,
                                        const std::string& created_at,
                                        const CollectionSettings& settings) {
  Result<SqliteStatement> insert = connection.prepare(
      "INSERT INTO collections (name, created_at, uid) "
      "VALUES (?1, ?2, lower(hex(randomblob(16)))) RETURNING id, uid");
  if (!insert) return insert.error();
  Result<bool> done = insert->bind_text(1, name).bind_text(2, created_at).step();
  if (!done) return done.error();
  if (!*done) return make_error("storage_error", "inserting collection " + name + " gave no row");
  CollectionRow row;
  row.row = insert->column_int64(0);
  row.info = CollectionInfo{name, 0, created_at, settings, 1, insert->column_text(1)};
  Result<bool> finished = insert->step();  // RETURNING's statement ends on its next step
  if (!finished) return finished.error();
  Result<bool> written = write_settings(connection, row.row, settings);
  if (!written) return written.error();
  return row;
}

Result<bool> delete_collection_row(SqliteConnection& connection, std::int64_t row) {
  Result<SqliteStatement> remove = connection.prepare("DELETE FROM collections WHERE id = ?1");
  if (!remove) return remove.error();
  return remove->bind_int64(1, row).run();
}

}  // namespace reebdex
