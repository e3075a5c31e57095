#include "storage/settings_table.h"

#include <zlib.h>

#include <map>
#include <set>

namespace reebdex {
namespace {

// The row that holds the others' checksum: a key no setting can have.
constexpr const char* kChecksumKey = "#checksum";

using SettingRows = std::map<std::string, std::string>;

// CRC-32 of the collection's row id and its setting rows, in key order.
std::string rows_checksum(std::int64_t collection_row, const SettingRows& rows) {
  std::string text = std::to_string(collection_row) + "\n";
  for (const auto& [key, value] : rows)
    if (key != kChecksumKey) text += key + "=" + value + "\n";
  return std::to_string(
      crc32_z(crc32_z(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(text.data()), text.size()));
}

Result<SettingRows> setting_rows(SqliteConnection& connection, std::int64_t collection_row) {
  Result<SqliteStatement> select =
      connection.prepare("SELECT key, value FROM collection_settings WHERE collection_id = ?1");
  if (!select) return select.error();
  select->bind_int64(1, collection_row);
  SettingRows rows;
  for (;;) {
    Result<bool> row = select->step();
    if (!row) return row.error();
    if (!*row) return rows;
    rows[select->column_text(0)] = select->column_text(1);
  }
}

Result<bool> write_checksum(SqliteConnection& connection, std::int64_t collection_row) {
  Result<SettingRows> rows = setting_rows(connection, collection_row);
  if (!rows) return rows.error();
  Result<SqliteStatement> insert = connection.prepare(
      "INSERT OR REPLACE INTO collection_settings (collection_id, key, value) VALUES (?1, ?2, ?3)");
  if (!insert) return insert.error();
  return insert->bind_int64(1, collection_row)
      .bind_text(2, kChecksumKey)
      .bind_text(3, rows_checksum(collection_row, *rows))
      .run();
}

}  // namespace

Result<CollectionSettings> read_settings(SqliteConnection& connection,
                                         std::int64_t collection_row) {
  Result<SettingRows> rows = setting_rows(connection, collection_row);
  if (!rows) return rows.error();
  const auto checksum = rows->find(kChecksumKey);
  if (checksum == rows->end() || checksum->second != rows_checksum(collection_row, *rows))
    return make_error("storage_corrupt",
                      "its settings do not match their checksum (a row was changed or lost "
                      "outside reebdex): restore a snapshot");
  CollectionSettings settings;
  std::set<std::string> seen;
  for (const auto& [key, value] : *rows) {
    if (key == kChecksumKey) continue;
    if (auto refused = set_setting(settings, key, value, true))
      return make_error("storage_corrupt", "a stored setting: " + refused->message);
    seen.insert(key);
  }
  for (const SettingSpec& spec : collection_setting_specs())
    if (seen.count(std::string(spec.name)) == 0 && !spec.absent_text.empty())
      set_setting(settings, spec.name, spec.absent_text, true);  // cannot refuse: reebdex's own
    else if (!seen.count(std::string(spec.name)))
      return make_error("storage_corrupt",
                        "a collection has no stored setting " + std::string(spec.name));
  return settings;
}

Result<bool> write_settings(SqliteConnection& connection, std::int64_t collection_row,
                            const CollectionSettings& settings) {
  Result<SqliteStatement> insert = connection.prepare(
      "INSERT OR REPLACE INTO collection_settings (collection_id, key, value) VALUES (?1, ?2, ?3)");
  if (!insert) return insert.error();
  for (const auto& [key, value] : setting_texts(settings)) {
    insert->reset();
    Result<bool> done =
        insert->bind_int64(1, collection_row).bind_text(2, key).bind_text(3, value).run();
    if (!done) return done.error();
  }
  return write_checksum(connection, collection_row);
}

Result<bool> fill_settings_checksums(SqliteConnection& connection) {
  Result<SqliteStatement> collections = connection.prepare("SELECT id FROM collections");
  if (!collections) return collections.error();
  std::vector<std::int64_t> rows;
  for (;;) {
    Result<bool> row = collections->step();
    if (!row) return row.error();
    if (!*row) break;
    rows.push_back(collections->column_int64(0));
  }
  for (std::int64_t row : rows)
    if (Result<bool> done = write_checksum(connection, row); !done) return done;
  return true;
}

Result<bool> write_settings_generation(SqliteConnection& connection, std::int64_t collection_row,
                                       std::int64_t generation) {
  Result<SqliteStatement> update =
      connection.prepare("UPDATE collections SET settings_generation = ?2 WHERE id = ?1");
  if (!update) return update.error();
  return update->bind_int64(1, collection_row).bind_int64(2, generation).run();
}

}  // namespace reebdex
