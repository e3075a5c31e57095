#include "storage/settings_table.h"

#include <set>

namespace reebdex {

Result<CollectionSettings> read_settings(SqliteConnection& connection,
                                         std::int64_t collection_row) {
  Result<SqliteStatement> select =
      connection.prepare("SELECT key, value FROM collection_settings WHERE collection_id = ?1");
  if (!select) return select.error();
  select->bind_int64(1, collection_row);
  CollectionSettings settings;
  std::set<std::string> seen;
  for (;;) {
    Result<bool> row = select->step();
    if (!row) return row.error();
    if (!*row) break;
    const std::string key = select->column_text(0), value = select->column_text(1);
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
