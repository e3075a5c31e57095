#include "storage/model_rows.h"

namespace reebdex {

Result<ModelRows> read_model_rows(ChartReader& charts, SpectrumReader& spectra,
                                  RigidTermsReader* rigid, std::int64_t model_row) {
  return read_model_rows(charts, model_row, spectra.spectrum_of(model_row),
                         rigid ? rigid->terms_of(model_row) : StoredRigidTerms{});
}

Result<ModelRows> read_model_rows(ChartReader& charts, std::int64_t model_row,
                                  Result<std::vector<double>> spectrum,
                                  Result<StoredRigidTerms> rigid) {
  ModelRows rows;
  Result<bool> read =
      read_model_rows_into(charts, model_row, std::move(spectrum), std::move(rigid), rows);
  if (!read) return read.error();
  return rows;
}

Result<bool> read_model_rows_into(ChartReader& charts, std::int64_t model_row,
                                  Result<std::vector<double>> spectrum,
                                  Result<StoredRigidTerms> rigid, ModelRows& rows) {
  Result<bool> stored = charts.read_into(model_row, rows.charts);
  rows.damage.reset();
  for (const Error* e : {stored ? nullptr : &stored.error(), spectrum ? nullptr : &spectrum.error(),
                         rigid ? nullptr : &rigid.error()})
    if (e) {
      if (e->code != "model_damaged") return *e;
      rows.damage = e->message;
      rows.charts.clear();
      rows.spectrum.clear();
      rows.rigid = {};
      return true;
    }
  rows.spectrum = std::move(*spectrum);
  rows.rigid = std::move(*rigid);
  return true;
}

}  // namespace reebdex
