// The first snapshot, from every row of the database: collections by name, models by external
// id, each model's ChartSet rebuilt from its chart rows as core's chart_set() builds it.
#pragma once

#include <memory>

#include "core/base/result.h"
#include "storage/model_index.h"
#include "storage/sqlite_connection.h"

namespace reebdex {

// "storage_corrupt" if any chart row is damaged (the index would rank wrongly otherwise).
Result<std::shared_ptr<const IndexSnapshot>> load_snapshot(SqliteConnection& connection);

}  // namespace reebdex
