#include "storage/model_copies.h"

#include <sqlite3.h>

#include <algorithm>
#include <cstdint>

#include "storage/chart_blob.h"
#include "storage/index_connection.h"
#include "storage/model_check_table.h"
#include "storage/not_found_errors.h"
#include "storage/sqlite_transaction.h"

namespace reebdex {
namespace {

// perturbed_samples(samples, model_row, chart_index): the 256-byte BLOB with each float times
// a factor in [0.95, 1.05] from a hash of the three; other BLOBs unchanged.
void perturbed_samples(sqlite3_context* context, int, sqlite3_value** values) {
  const int bytes = sqlite3_value_bytes(values[0]);
  const auto* in = static_cast<const unsigned char*>(sqlite3_value_blob(values[0]));
  if (bytes != int(kChartBlobBytes) || in == nullptr) {
    sqlite3_result_value(context, values[0]);
    return;
  }
  std::string blob(reinterpret_cast<const char*>(in), std::size_t(bytes));
  Result<Signature> samples = decode_chart_samples(blob);
  std::uint64_t state = std::uint64_t(sqlite3_value_int64(values[1])) * 0x9E3779B97F4A7C15ull ^
                        std::uint64_t(sqlite3_value_int64(values[2])) * 0xBF58476D1CE4E5B9ull;
  for (float& x : *samples) {
    state ^= state >> 31;
    state *= 0x94D049BB133111EBull;
    state ^= state >> 29;
    x *= 0.95f + 0.1f * float(state >> 40) / float(1ull << 24);
  }
  blob = encode_chart_samples(*samples);
  sqlite3_result_blob(context, blob.data(), int(blob.size()), SQLITE_TRANSIENT);
}

}  // namespace

Result<bool> add_model_copies(const std::string& path, const std::string& collection,
                              const std::string& id, int copies, bool perturbed, int buckets) {
  if (copies <= 0) return true;
  Result<SqliteConnection> connection = open_index_connection(path);
  if (!connection) return connection.error();
  if (sqlite3_create_function_v2(connection->handle(), "perturbed_samples", 3,
                                 SQLITE_UTF8 | SQLITE_DETERMINISTIC, nullptr, perturbed_samples,
                                 nullptr, nullptr, nullptr) != SQLITE_OK)
    return make_error("storage_error", "cannot register perturbed_samples");
  Result<SqliteTransaction> transaction = SqliteTransaction::begin(*connection);
  if (!transaction) return transaction.error();
  Result<SqliteStatement> source = connection->prepare(
      "SELECT m.id FROM models m JOIN collections c ON c.id = m.collection_id "
      "WHERE c.name = ?1 AND m.external_id = ?2");
  if (!source) return source.error();
  Result<bool> found = source->bind_text(1, collection).bind_text(2, id).step();
  if (!found) return found.error();
  if (!*found) return model_not_found(collection, id);
  const std::string from = std::to_string(source->column_int64(0));
  source->reset();  // its read of models would lock the table the inserts write
  const std::string last = std::to_string(copies);
  const auto bucket = [&](const std::string& i) {
    return "(" + i + " % " + std::to_string(std::max(buckets, 1)) + ")";
  };
  // The copies are the rows made after this one.
  Result<std::string> newest = connection->query_text("SELECT max(id) FROM models");
  if (!newest) return newest.error();
  Result<bool> done = connection->execute(
      "CREATE TEMP TABLE copies AS WITH RECURSIVE n(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM "
      "n WHERE i < " +
      last +
      ") SELECT i FROM n;"
      "INSERT INTO models (collection_id, external_id, label, vertices, faces, genus, "
      "surface_area, content_hash, signature_version, mesh_format, mesh_size, created_at, mesh) "
      "SELECT m.collection_id, m.external_id || printf('-%07d', n.i), " +
      std::string(buckets > 0 ? "m.label || '-' || " + bucket("n.i") : "m.label") +
      ", m.vertices, "
      "m.faces, m.genus, m.surface_area, m.content_hash, m.signature_version, m.mesh_format, 0, "
      "m.created_at, x'' FROM models m, copies n WHERE m.id = " +
      from +
      ";"
      "INSERT INTO charts SELECT m.id, c.chart_index, c.chart_id, c.type, c.at_minimum, "
      "c.area_ratio, c.f_span_ratio, c.perimeter_short, c.perimeter_long, c.face_count, " +
      std::string(perturbed ? "perturbed_samples(c.samples, m.id, c.chart_index)" : "c.samples") +
      ", c.lower_node, c.upper_node FROM models m, charts c WHERE m.id > " + *newest +
      " AND c.model_id = " + from +
      ";"
      "INSERT INTO spectra SELECT m.id, s.eigenvalues FROM models m, spectra s "
      "WHERE m.id > " +
      *newest + " AND s.model_id = " + from +
      ";"
      "INSERT INTO rigid_terms SELECT m.id, r.version, r.panorama, r.d2 FROM models m, "
      "rigid_terms r WHERE m.id > " +
      *newest + " AND r.model_id = " + from + ";" +
      // A copy's number is the end of its id.
      (buckets > 0 ? "INSERT INTO payloads SELECT id, json_object('bucket', " + bucket("i") +
                         ", 'copy', i) FROM (SELECT id, CAST(substr(external_id, -7) AS INTEGER) "
                         "AS i FROM models WHERE id > " +
                         *newest + ");"
                   : std::string()) +
      "DROP TABLE copies;");
  if (done) done = fill_model_checks(*connection);
  if (!done) return done;
  return transaction->commit();
}

}  // namespace reebdex
