// Reading and writing rows of the collections table (see schema_migrations.cpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "storage/model_index.h"
#include "storage/sqlite_connection.h"

namespace reebdex {

struct CollectionRow {
  std::int64_t row = 0;  // collections.id
  CollectionInfo info;   // with its model count, settings and their generation
};

// Counting a collection's models reads its whole index of models (about 30 ms at a million):
// writes and single-model reads skip it, and their CollectionRow says 0 models.
enum class ModelCount { counted, skipped };

Result<std::optional<CollectionRow>> find_collection(SqliteConnection& connection,
                                                     const std::string& name,
                                                     ModelCount count = ModelCount::counted);
// As find_collection, but "collection_not_found" when there is none.
Result<CollectionRow> existing_collection(SqliteConnection& connection, const std::string& name,
                                          ModelCount count = ModelCount::counted);
// By name, as the snapshot sorts them.
Result<std::vector<CollectionRow>> all_collections(SqliteConnection& connection);
// With its settings (generation 1) and a new uid, never given to another collection.
Result<CollectionRow> insert_collection(SqliteConnection& connection, const std::string& name,
                                        const std::string& created_at,
                                        const CollectionSettings& settings);
// Its models and their charts go with it (ON DELETE CASCADE).
Result<bool> delete_collection_row(SqliteConnection& connection, std::int64_t row);

}  // namespace reebdex
