// A model's chart and spectrum rows as read: whole, or with why they cannot be (a damaged BLOB, a
// type that is no chart type). The one place that tells a model's damage from the file's own
// failures, for the snapshot's load and the checksums' migration alike.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "storage/chart_table.h"
#include "storage/spectrum_table.h"
#include "storage/stored_chart.h"

namespace reebdex {

struct ModelRows {
  std::vector<StoredChart> charts;
  std::vector<double> spectrum;       // the eigenvalues; empty: none
  std::optional<std::string> damage;  // set: the rows are damaged, charts and spectrum empty
};

// Errors are the file's (SQLite cannot read it); a damaged model is a value.
Result<ModelRows> read_model_rows(ChartReader& charts, SpectrumReader& spectra,
                                  std::int64_t model_row);
// The same with the spectrum already read (the snapshot's load reads it with the model's key).
Result<ModelRows> read_model_rows(ChartReader& charts, std::int64_t model_row,
                                  Result<std::vector<double>> spectrum);

}  // namespace reebdex
