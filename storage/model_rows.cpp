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
  Result<std::vector<StoredChart>> stored = charts.charts_of(model_row);
  ModelRows rows;
  for (const Error* e : {stored ? nullptr : &stored.error(), spectrum ? nullptr : &spectrum.error(),
                         rigid ? nullptr : &rigid.error()})
    if (e) {
      if (e->code != "model_damaged") return *e;
      rows.damage = e->message;
      return rows;
    }
  rows.charts = std::move(*stored);
  rows.spectrum = std::move(*spectrum);
  rows.rigid = std::move(*rigid);
  return rows;
}

}  // namespace reebdex
