#include "storage/spectrum_table.h"

#include <bit>
#include <cmath>
#include <limits>
#include <string>

namespace reebdex {
namespace {

static_assert(sizeof(double) == 8 && std::numeric_limits<double>::is_iec559,
              "eigenvalues are stored as IEEE float64");

std::string encode_eigenvalues(const std::vector<double>& eigenvalues) {
  std::string blob(eigenvalues.size() * 8, '\0');
  for (std::size_t k = 0; k < eigenvalues.size(); ++k) {
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(eigenvalues[k]);
    for (int byte = 0; byte < 8; ++byte)
      blob[8 * k + std::size_t(byte)] = static_cast<char>((bits >> (8 * byte)) & 0xffu);
  }
  return blob;
}

// What a spectrum may hold (core's are positive and finite); anything else is refused both ways.
bool is_eigenvalue(double e) {
  return e > 0 && std::isfinite(e);
}

Error corrupt_spectrum(std::int64_t model_row, const std::string& why) {
  return make_error("model_damaged",
                    "model row " + std::to_string(model_row) + " has a damaged spectrum: " + why);
}

Result<std::vector<double>> decode_eigenvalues(std::string_view blob, std::int64_t model_row) {
  if (blob.size() % 8 != 0)
    return corrupt_spectrum(model_row, std::to_string(blob.size()) + " bytes");
  std::vector<double> eigenvalues(blob.size() / 8);
  for (std::size_t k = 0; k < eigenvalues.size(); ++k) {
    std::uint64_t bits = 0;
    for (int byte = 0; byte < 8; ++byte)
      bits |= std::uint64_t(static_cast<unsigned char>(blob[8 * k + std::size_t(byte)]))
              << (8 * byte);
    eigenvalues[k] = std::bit_cast<double>(bits);
    if (!is_eigenvalue(eigenvalues[k]))
      return corrupt_spectrum(model_row,
                              "eigenvalue " + std::to_string(k + 1) + " is not positive");
  }
  return eigenvalues;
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
  return insert->bind_int64(1, model_row).bind_blob(2, encode_eigenvalues(eigenvalues)).run();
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
