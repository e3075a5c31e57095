// A model's chart, spectrum and rigid terms rows as read: whole, or with why they cannot be (a
// damaged BLOB, a type that is no chart type). The one place that tells a model's damage from the
// file's own failures, for the snapshot's load and the checksums' migration alike.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "storage/chart_table.h"
#include "storage/rigid_table.h"
#include "storage/spectrum_table.h"
#include "storage/stored_chart.h"

namespace reebdex {

struct ModelRows {
  std::vector<StoredChart> charts;
  std::vector<double> spectrum;       // the eigenvalues; empty: none
  StoredRigidTerms rigid;             // empty: none
  std::optional<std::string> damage;  // set: the rows are damaged, the rest empty
};

// Errors are the file's (SQLite cannot read it); a damaged model is a value. Without a rigid
// terms reader (a file before version 9), the model has none.
Result<ModelRows> read_model_rows(ChartReader& charts, SpectrumReader& spectra,
                                  RigidTermsReader* rigid, std::int64_t model_row);
// The same with the spectrum and rigid terms already read (the snapshot's load reads them with
// the model's key).
Result<ModelRows> read_model_rows(ChartReader& charts, std::int64_t model_row,
                                  Result<std::vector<double>> spectrum,
                                  Result<StoredRigidTerms> rigid);
// The same into `rows`, whose charts' storage is reused (the snapshot's load).
Result<bool> read_model_rows_into(ChartReader& charts, std::int64_t model_row,
                                  Result<std::vector<double>> spectrum,
                                  Result<StoredRigidTerms> rigid, ModelRows& rows);

}  // namespace reebdex
