// Reading and writing rows of the models table (see schema_migrations.cpp). Models are listed
// in external-id order (bytewise, as SQLite's BINARY collation and std::string compare), the
// order of the snapshot.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "storage/model_index.h"
#include "storage/sqlite_connection.h"

namespace reebdex {

// A model's row as a write stores it. summary.charts is not a column: it is counted from the
// charts table when read.
struct ModelRow {
  ModelSummary summary;
  std::string mesh_format;
  std::int64_t mesh_size = 0;   // uncompressed
  std::string compressed_mesh;  // zlib
};

struct FoundModel {
  std::int64_t row = 0;  // models.id
  ModelSummary summary;
};

// What the snapshot keeps of a model, besides its charts.
struct ModelKey {
  std::int64_t row = 0;
  std::string id, label;
};

struct CompressedMesh {
  std::string format, label;
  std::int64_t size = 0;
  std::string data;
  std::string content_hash;  // of the uploaded bytes, which the data must decompress to
};

Result<std::optional<FoundModel>> find_model(SqliteConnection& connection,
                                             std::int64_t collection_row, const std::string& id);
Result<std::vector<ModelSummary>> model_page(SqliteConnection& connection,
                                             std::int64_t collection_row, std::int64_t offset,
                                             std::int64_t limit);
Result<std::optional<CompressedMesh>> find_mesh(SqliteConnection& connection,
                                                std::int64_t collection_row, const std::string& id);

struct ModelContent {
  std::int64_t row = 0;
  std::string id, content_hash, label;
  SharedPayload payload;
};
// The first id (bytewise) of the collection's models uploaded with these bytes, if any.
Result<std::optional<std::string>> find_model_with_content(SqliteConnection& connection,
                                                           std::int64_t collection_row,
                                                           const std::string& content_hash);
// In external-id order.
Result<std::vector<ModelContent>> model_contents(SqliteConnection& connection,
                                                 std::int64_t collection_row);

Result<std::int64_t> insert_model(SqliteConnection& connection, std::int64_t collection_row,
                                  const ModelRow& model);
// Everything but the external id and created_at, which stay those of the first write.
Result<bool> update_model(SqliteConnection& connection, std::int64_t model_row,
                          const ModelRow& model);
// The columns an analysis sets, from charts made again (the signature version is this build's).
Result<bool> update_model_analysis(SqliteConnection& connection, std::int64_t model_row,
                                   const RebuiltCharts& rebuilt);
// Its charts go with it (ON DELETE CASCADE).
Result<bool> delete_model_row(SqliteConnection& connection, std::int64_t model_row);

}  // namespace reebdex
