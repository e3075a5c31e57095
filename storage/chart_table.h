// Reading and writing rows of the charts table (see schema_migrations.cpp).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/base/result.h"
#include "storage/sqlite_connection.h"
#include "storage/stored_chart.h"

namespace reebdex {

// Binds ?1..?11 to the columns every schema version's charts table has, in its order (model_id,
// chart_index, chart_id, type, at_minimum, area_ratio, f_span_ratio, perimeter_short,
// perimeter_long, face_count, samples): insert_charts' first eleven, and a test's version-1 rows.
void bind_chart_columns(SqliteStatement& statement, std::int64_t model_row,
                        const StoredChart& chart);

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
  // The same into `charts` (emptied first), whose storage is reused: the load reads a million
  // models' charts through two batches of buffers instead of allocating and freeing each one's.
  Result<bool> read_into(std::int64_t model_row, std::vector<StoredChart>& charts);

 private:
  explicit ChartReader(SqliteStatement statement) : statement_(std::move(statement)) {}
  SqliteStatement statement_;
};

}  // namespace reebdex
