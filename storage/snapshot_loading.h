// The first snapshot, from every row of the database: collections by name, models by external
// id, each model's ChartSet rebuilt from its chart rows as core's chart_set() builds it, once its
// rows are checked (storage/model_check.h).
#pragma once

#include <memory>
#include <string>

#include "core/base/result.h"
#include "storage/chart_companion.h"
#include "storage/model_index.h"
#include "storage/sqlite_connection.h"

namespace reebdex {

// A model whose rows are damaged (unreadable BLOBs, a checksum that does not match, values no
// analysis gives, too few eigenvalues) is left out and listed in its collection's `damaged`.
// Errors are the file's: SQLite cannot read it ("storage_corrupt" for a malformed file).
// With `charts_beside` (the index file's path), each collection's chart sets are placed in a
// ChartArena in the file's directory (storage/chart_arena.h); without, on the heap.
// With `companion`, each collection's models are its records instead of its rows
// (storage/chart_companion.h): "companion_stale" or "storage_corrupt" when it cannot give them.
Result<std::shared_ptr<const IndexSnapshot>> load_snapshot(
    SqliteConnection& connection, const std::string& charts_beside = "",
    const ChartCompanion* companion = nullptr);

struct LoadedIndex {
  std::shared_ptr<const IndexSnapshot> snapshot;
  std::int64_t generation = 0;  // the index's, as its rows were read (storage/index_generation.h)
  bool from_companion = false;
  std::string companion_refused;  // why the companion was not read; "" when it was or none tried
};

// In one read transaction: the index's generation, then the snapshot from the companion at
// `companion_path` if it was written at that generation and every record of it holds, else from
// the rows (load_snapshot). "" for no companion (an index in memory).
Result<LoadedIndex> load_index(SqliteConnection& connection, const std::string& charts_beside,
                               const std::string& companion_path);

// Damaged and lost models of every collection.
std::int64_t damaged_models(const IndexSnapshot& snapshot);

// Which models are damaged, and how many rows are lost, by collection (storage/index_opening.h).
ModelDamage damage_of(const IndexSnapshot& snapshot);

}  // namespace reebdex
