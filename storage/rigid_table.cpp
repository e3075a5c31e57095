#include "storage/rigid_table.h"

#include <cmath>
#include <string>

#include "storage/little_endian_floats.h"

namespace reebdex {
namespace {

// What either term may hold: magnitudes and histogram shares, finite and non-negative.
bool is_term_value(float v) {
  return v >= 0 && std::isfinite(v);
}

// Why terms of this version cannot be a model's, if they cannot (other versions: values only).
std::optional<std::string> implausible_terms(int version, const std::vector<float>& panorama,
                                             const std::vector<float>& d2) {
  if (version == kPanoramaVersion && panorama.size() != panorama_size())
    return std::to_string(panorama.size()) + " panorama values where version " +
           std::to_string(version) + " has " + std::to_string(panorama_size());
  if (version == kPanoramaVersion && d2.size() != std::size_t(kD2Bins))
    return std::to_string(d2.size()) + " D2 bins where version " + std::to_string(version) +
           " has " + std::to_string(kD2Bins);
  for (const std::vector<float>* values : {&panorama, &d2})
    for (std::size_t k = 0; k < values->size(); ++k)
      if (!is_term_value((*values)[k]))
        return "value " + std::to_string(k + 1) + " is not a finite non-negative number";
  return std::nullopt;
}

Error damaged_terms(std::int64_t model_row, const std::string& why) {
  return make_error("model_damaged",
                    "model row " + std::to_string(model_row) + " has damaged rigid terms: " + why);
}

}  // namespace

Result<StoredRigidTerms> decode_rigid_terms(const std::optional<RigidTermsColumns>& row,
                                            std::int64_t model_row) {
  if (!row) return StoredRigidTerms{};
  std::optional<std::vector<float>> panorama = decode_little_endian<float>(row->panorama);
  std::optional<std::vector<float>> d2 = decode_little_endian<float>(row->d2);
  if (!panorama || !d2)
    return damaged_terms(model_row, std::to_string(row->panorama.size()) + " and " +
                                        std::to_string(row->d2.size()) + " bytes");
  if (row->version <= 0 || row->version > std::numeric_limits<int>::max())
    return damaged_terms(model_row, "version " + std::to_string(row->version));
  const int version = int(row->version);
  if (panorama->empty()) return damaged_terms(model_row, "no panorama values");
  if (auto why = implausible_terms(version, *panorama, *d2)) return damaged_terms(model_row, *why);
  return StoredRigidTerms{version, std::move(*panorama), std::move(*d2)};
}

Result<bool> write_rigid_terms(SqliteConnection& connection, std::int64_t model_row,
                               const StoredRigidTerms& terms) {
  // What a load would refuse is never written (core gives none such: panoramic_views.h).
  if (!terms.empty())
    if (auto why = implausible_terms(terms.version, terms.panorama, terms.d2))
      return make_error("storage_error",
                        "model row " + std::to_string(model_row) + ": rigid terms with " + *why);
  Result<SqliteStatement> remove =
      connection.prepare("DELETE FROM rigid_terms WHERE model_id = ?1");
  if (!remove) return remove.error();
  Result<bool> done = remove->bind_int64(1, model_row).run();
  if (!done || terms.empty()) return done;
  Result<SqliteStatement> insert = connection.prepare(
      "INSERT INTO rigid_terms (model_id, version, panorama, d2) VALUES (?1, ?2, ?3, ?4)");
  if (!insert) return insert.error();
  return insert->bind_int64(1, model_row)
      .bind_int64(2, terms.version)
      .bind_blob(3, encode_little_endian(std::span<const float>(terms.panorama)))
      .bind_blob(4, encode_little_endian(std::span<const float>(terms.d2)))
      .run();
}

Result<RigidTermsReader> RigidTermsReader::prepare(SqliteConnection& connection) {
  Result<SqliteStatement> select =
      connection.prepare("SELECT version, panorama, d2 FROM rigid_terms WHERE model_id = ?1");
  if (!select) return select.error();
  return RigidTermsReader(std::move(*select));
}

Result<StoredRigidTerms> RigidTermsReader::terms_of(std::int64_t model_row) {
  statement_.reset();
  statement_.bind_int64(1, model_row);
  Result<bool> row = statement_.step();
  if (!row) return row.error();
  std::optional<RigidTermsColumns> columns;
  if (*row)
    columns = RigidTermsColumns{statement_.column_int64(0), statement_.column_blob(1),
                                statement_.column_blob(2)};
  Result<StoredRigidTerms> terms = decode_rigid_terms(columns, model_row);
  statement_.reset();  // releases the read of the table
  return terms;
}

}  // namespace reebdex
