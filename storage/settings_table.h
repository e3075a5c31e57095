// Reading and writing a collection's settings (the collection_settings table, schema version 2)
// and its settings generation.
#pragma once

#include <cstdint>

#include "core/base/result.h"
#include "core/pipeline/collection_settings.h"
#include "storage/sqlite_connection.h"

namespace reebdex {

// "storage_corrupt" when a setting is missing, unknown or does not parse (every collection has
// every setting from its creation, or from migration 2, on), or when the rows do not match their
// checksum (docs/storage.md, Damage: a row changed or lost, which a setting's absent value would
// otherwise hide).
Result<CollectionSettings> read_settings(SqliteConnection& connection, std::int64_t collection_row);
// Every setting, replacing what was there, and the rows' checksum.
Result<bool> write_settings(SqliteConnection& connection, std::int64_t collection_row,
                            const CollectionSettings& settings);

// The version-4 migration's step for settings: each collection's checksum over its rows as they
// are.
Result<bool> fill_settings_checksums(SqliteConnection& connection);
Result<bool> write_settings_generation(SqliteConnection& connection, std::int64_t collection_row,
                                       std::int64_t generation);

}  // namespace reebdex
