#include "storage/spectrum_table.h"

#include <cmath>
#include <string>

#include "storage/little_endian_floats.h"

namespace reebdex {
namespace {

// What a spectrum may hold (core's are positive and finite); anything else is refused both ways.
bool is_eigenvalue(double e) {
  return e > 0 && std::isfinite(e);
}

Error corrupt_spectrum(std::int64_t model_row, const std::string& why) {
  return make_error("model_damaged",
                    "model row " + std::to_string(model_row) + " has a damaged spectrum: " + why);
}

Result<std::vector<double>> decode_eigenvalues(std::string_view blob, std::int64_t model_row) {
  std::optional<std::vector<double>> eigenvalues = decode_little_endian<double>(blob);
  if (!eigenvalues) return corrupt_spectrum(model_row, std::to_string(blob.size()) + " bytes");
  for (std::size_t k = 0; k < eigenvalues->size(); ++k)
    if (!is_eigenvalue((*eigenvalues)[k]))
      return corrupt_spectrum(model_row,
                              "eigenvalue " + std::to_string(k + 1) + " is not positive");
  return *std::move(eigenvalues);
}

}  // namespace

Result<std::vector<double>> decode_spectrum(const std::optional<std::string_view>& blob,
                                            std::int64_t model_row) {
  if (!blob) return std::vector<double>{};
  return decode_eigenvalues(*blob, model_row);
}

Result<bool> write_spectrum(SqliteConnection& connection, std::int64_t model_row,
                            const std::vector<double>& eigenvalues) {
  // What a load would refuse is never written (core gives none such: laplace_spectrum.h).
  for (double e : eigenvalues)
    if (!is_eigenvalue(e))
      return make_error("storage_error",
                        "model row " + std::to_string(model_row) +
                            ": a spectrum with an eigenvalue that is not positive");
  Result<SqliteStatement> remove = connection.prepare("DELETE FROM spectra WHERE model_id = ?1");
  if (!remove) return remove.error();
  Result<bool> done = remove->bind_int64(1, model_row).run();
  if (!done || eigenvalues.empty()) return done;
  Result<SqliteStatement> insert =
      connection.prepare("INSERT INTO spectra (model_id, eigenvalues) VALUES (?1, ?2)");
  if (!insert) return insert.error();
  return insert->bind_int64(1, model_row)
      .bind_blob(2, encode_little_endian(std::span<const double>(eigenvalues)))
      .run();
}

Result<SpectrumReader> SpectrumReader::prepare(SqliteConnection& connection) {
  Result<SqliteStatement> select =
      connection.prepare("SELECT eigenvalues FROM spectra WHERE model_id = ?1");
  if (!select) return select.error();
  return SpectrumReader(std::move(*select));
}

Result<std::vector<double>> SpectrumReader::spectrum_of(std::int64_t model_row) {
  statement_.reset();
  statement_.bind_int64(1, model_row);
  Result<bool> row = statement_.step();
  if (!row) return row.error();
  Result<std::vector<double>> eigenvalues = decode_spectrum(
      *row ? std::optional<std::string_view>(statement_.column_blob(0)) : std::nullopt, model_row);
  statement_.reset();  // releases the read of the table
  return eigenvalues;
}

}  // namespace reebdex
