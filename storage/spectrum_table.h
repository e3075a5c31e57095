// Reading and writing rows of the spectra table (see schema_migrations.cpp): each model's
// Laplace-Beltrami eigenvalues as little-endian IEEE float64, so that a copy of the index reads
// back the very values written. A model analysed without a spectrum has no row.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "storage/sqlite_connection.h"
#include "storage/sqlite_statement.h"

namespace reebdex {

// Replaces the model's spectrum; an empty one deletes its row. "storage_error" for a value that is
// not positive and finite (which a load would refuse).
Result<bool> write_spectrum(SqliteConnection& connection, std::int64_t model_row,
                            const std::vector<double>& eigenvalues);

// A spectra row's BLOB as eigenvalues (none: the model has no row, an empty spectrum).
// "model_damaged" for a BLOB whose length is not a multiple of 8 bytes, or a value that is not a
// positive finite number.
Result<std::vector<double>> decode_spectrum(const std::optional<std::string_view>& blob,
                                            std::int64_t model_row);

// Reads the spectra of one model after another with one prepared statement.
class SpectrumReader {
 public:
  static Result<SpectrumReader> prepare(SqliteConnection& connection);
  // Empty when the model has none. "model_damaged" for a BLOB whose length is not a multiple
  // of 8 bytes, or a value that is not a positive finite number.
  Result<std::vector<double>> spectrum_of(std::int64_t model_row);

 private:
  explicit SpectrumReader(SqliteStatement statement) : statement_(std::move(statement)) {}
  SqliteStatement statement_;
};

}  // namespace reebdex
