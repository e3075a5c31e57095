// Reading and writing rows of the thumbnails table (see schema_migrations.cpp): each model's
// picture (a PNG, core/drawing/chart_thumbnail.h), made when it is analysed and stored beside it,
// so that a page of results costs no analysis. Models stored before schema 6 have no row.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/base/result.h"
#include "storage/sqlite_connection.h"

namespace reebdex {

// Replaces the model's thumbnail; empty bytes delete its row.
Result<bool> write_thumbnail(SqliteConnection& connection, std::int64_t model_row,
                             std::string_view png);

// The thumbnail of the model `id` of a collection: nullopt when the model has none, and
// `model_found` (if given) says whether the model exists at all.
Result<std::optional<std::string>> find_thumbnail(SqliteConnection& connection,
                                                  std::int64_t collection_row,
                                                  const std::string& id, bool* model_found);

}  // namespace reebdex
