// The writes, each run inside a transaction that the caller commits: each changes the rows
// and returns, with its answer, the snapshot to publish once the COMMIT has succeeded. Building
// the snapshot before committing means nothing can fail between COMMIT and publication.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "storage/model_index.h"
#include "storage/prepared_model.h"
#include "storage/sqlite_connection.h"

namespace reebdex {

template <class T>
struct WriteOutcome {
  T answer;
  std::shared_ptr<const IndexSnapshot> snapshot;
};

Result<WriteOutcome<CollectionInfo>> insert_collection_write(SqliteConnection& connection,
                                                             const IndexSnapshot& current,
                                                             const std::string& name,
                                                             const CollectionSettings& settings);
Result<WriteOutcome<bool>> delete_collection_write(SqliteConnection& connection,
                                                   const IndexSnapshot& current,
                                                   const std::string& name);
// "collection_replaced" or "settings_changed" when the model was prepared against another
// collection of that name or under other settings (PreparedModel::prepared_against). Replacing
// keeps the model's row (and its created_at) and replaces all of its charts.
Result<WriteOutcome<ModelSummary>> put_model_write(SqliteConnection& connection,
                                                   const IndexSnapshot& current,
                                                   const std::string& collection,
                                                   PreparedModel& model, bool replace);
Result<WriteOutcome<ReplaceOutcome>> replace_charts_write(
    SqliteConnection& connection, const IndexSnapshot& current, const std::string& collection,
    const CollectionSettings& settings, const CollectionVersion& version,
    const RebuiltCollection& rebuilt, std::shared_ptr<ChartArena> arena);
Result<WriteOutcome<ModelSummary>> set_payload_write(SqliteConnection& connection,
                                                     const IndexSnapshot& current,
                                                     const std::string& collection,
                                                     const std::string& id,
                                                     const SharedPayload& payload);
Result<WriteOutcome<bool>> delete_model_write(SqliteConnection& connection,
                                              const IndexSnapshot& current,
                                              const std::string& collection, const std::string& id);

}  // namespace reebdex
