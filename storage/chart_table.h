// Reading and writing rows of the charts table (see schema_migrations.cpp).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/base/result.h"
#include "storage/sqlite_connection.h"
#include "storage/stored_chart.h"

namespace reebdex {

Result<bool> insert_charts(SqliteConnection& connection, std::int64_t model_row,
                           std::span<const StoredChart> charts);
Result<bool> delete_charts(SqliteConnection& connection, std::int64_t model_row);

// Reads the charts of one model after another with one prepared statement (loading the
// snapshot reads every model's).
class ChartReader {
 public:
  static Result<ChartReader> prepare(SqliteConnection& connection);
  // In chart_index order. "model_damaged" for samples of the wrong length, an unknown chart
  // type, or chart indices that are not 0, 1, 2, ...
  Result<std::vector<StoredChart>> charts_of(std::int64_t model_row);

 private:
  explicit ChartReader(SqliteStatement statement) : statement_(std::move(statement)) {}
  SqliteStatement statement_;
};

}  // namespace reebdex
