#include "storage/chart_table.h"

#include <string>

#include "storage/chart_blob.h"

namespace reebdex {
namespace {

void bind_optional(SqliteStatement& statement, int index, const std::optional<double>& value) {
  if (value) {
    statement.bind_double(index, *value);
  } else {
    statement.bind_null(index);
  }
}

void bind_optional(SqliteStatement& statement, int index, const std::optional<int>& value) {
  if (value) {
    statement.bind_int64(index, *value);
  } else {
    statement.bind_null(index);
  }
}

Error corrupt_chart(std::int64_t model_row, const std::string& why) {
  return make_error("model_damaged",
                    "model row " + std::to_string(model_row) + " has a damaged chart: " + why);
}

Result<StoredChart> read_chart(const SqliteStatement& row, std::int64_t model_row) {
  StoredChart chart;
  chart.chart_index = static_cast<int>(row.column_int64(0));
  chart.chart_id = static_cast<int>(row.column_int64(1));
  const std::int64_t type = row.column_int64(2);
  if (type != 0 && type != 1) return corrupt_chart(model_row, "type " + std::to_string(type));
  chart.type = type == 0 ? ChartType::disk : ChartType::annulus;
  chart.at_minimum = row.column_int64(3) != 0;
  chart.area_ratio = row.column_double(4);
  chart.f_span_ratio = row.column_double(5);
  if (!row.column_is_null(6)) chart.perimeter_short = row.column_double(6);
  if (!row.column_is_null(7)) chart.perimeter_long = row.column_double(7);
  chart.face_count = static_cast<int>(row.column_int64(8));
  Result<Signature> samples = decode_chart_samples(row.column_blob(9));
  if (!samples) return corrupt_chart(model_row, samples.error().message);
  chart.samples = *samples;
  if (!row.column_is_null(10)) chart.lower_node = static_cast<int>(row.column_int64(10));
  if (!row.column_is_null(11)) chart.upper_node = static_cast<int>(row.column_int64(11));
  return chart;
}

}  // namespace

void bind_chart_columns(SqliteStatement& statement, std::int64_t model_row,
                        const StoredChart& chart) {
  statement.bind_int64(1, model_row)
      .bind_int64(2, chart.chart_index)
      .bind_int64(3, chart.chart_id)
      .bind_int64(4, chart.type == ChartType::disk ? 0 : 1)
      .bind_int64(5, chart.at_minimum ? 1 : 0)
      .bind_double(6, chart.area_ratio)
      .bind_double(7, chart.f_span_ratio);
  bind_optional(statement, 8, chart.perimeter_short);
  bind_optional(statement, 9, chart.perimeter_long);
  statement.bind_int64(10, chart.face_count).bind_blob(11, encode_chart_samples(chart.samples));
}

Result<bool> insert_charts(SqliteConnection& connection, std::int64_t model_row,
                           std::span<const StoredChart> charts) {
  Result<SqliteStatement> insert = connection.prepare(
      "INSERT INTO charts (model_id, chart_index, chart_id, type, at_minimum, area_ratio, "
      "f_span_ratio, perimeter_short, perimeter_long, face_count, samples, lower_node, "
      "upper_node) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)");
  if (!insert) return insert.error();
  for (const StoredChart& chart : charts) {
    insert->reset();
    bind_chart_columns(*insert, model_row, chart);
    bind_optional(*insert, 12, chart.lower_node);
    bind_optional(*insert, 13, chart.upper_node);
    Result<bool> done = insert->run();
    if (!done) return done;
  }
  return true;
}

Result<bool> delete_charts(SqliteConnection& connection, std::int64_t model_row) {
  Result<SqliteStatement> remove = connection.prepare("DELETE FROM charts WHERE model_id = ?1");
  if (!remove) return remove.error();
  return remove->bind_int64(1, model_row).run();
}

Result<ChartReader> ChartReader::prepare(SqliteConnection& connection) {
  // Migration 4 reads the charts of a file older than version 7, which has no node columns.
  Result<std::string> nodes = connection.query_text(
      "SELECT count(*) FROM pragma_table_info('charts') WHERE name = 'lower_node'");
  if (!nodes) return nodes.error();
  Result<SqliteStatement> select = connection.prepare(
      "SELECT chart_index, chart_id, type, at_minimum, area_ratio, f_span_ratio, "
      "perimeter_short, perimeter_long, face_count, samples, " +
      std::string(*nodes == "0" ? "NULL, NULL" : "lower_node, upper_node") +
      " FROM charts WHERE model_id = ?1 ORDER BY chart_index");
  if (!select) return select.error();
  return ChartReader(std::move(*select));
}

Result<std::vector<StoredChart>> ChartReader::charts_of(std::int64_t model_row) {
  std::vector<StoredChart> charts;
  Result<bool> read = read_into(model_row, charts);
  if (!read) return read.error();
  return charts;
}

Result<bool> ChartReader::read_into(std::int64_t model_row, std::vector<StoredChart>& charts) {
  statement_.reset();
  statement_.bind_int64(1, model_row);
  charts.clear();
  for (;;) {
    Result<bool> row = statement_.step();
    if (!row) return row.error();
    if (!*row) break;
    Result<StoredChart> chart = read_chart(statement_, model_row);
    if (!chart) return chart.error();
    if (chart->chart_index != static_cast<int>(charts.size()))
      return corrupt_chart(model_row, "chart index " + std::to_string(chart->chart_index) +
                                          " where " + std::to_string(charts.size()) +
                                          " was expected");
    charts.push_back(std::move(*chart));
  }
  statement_.reset();  // releases the read of the table
  return true;
}

}  // namespace reebdex
