// Reading and writing a collection's settings (the collection_settings table, schema version 2)
// and its settings generation.
#pragma once

#include <cstdint>

#include "core/base/result.h"
#include "core/pipeline/collection_settings.h"
#include "storage/sqlite_connection.h"

namespace reebdex {

// "storage_corrupt" when a setting is missing, unknown or does not parse: every collection has
// every setting from its creation (or from migration 2) on.
Result<CollectionSettings> read_settings(SqliteConnection& connection, std::int64_t collection_row);
// Every setting, replacing what was there.
Result<bool> write_settings(SqliteConnection& connection, std::int64_t collection_row,
                            const CollectionSettings& settings);
Result<bool> write_settings_generation(SqliteConnection& connection, std::int64_t collection_row,
                                       std::int64_t generation);

}  // namespace reebdex
