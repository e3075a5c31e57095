// The index's generation (schema version 10): a random value that triggers change with every
// insert, update and delete in a table the load reads (collections and their settings, models,
// charts, spectra, checksums, payloads, rigid terms), whoever writes it. What the charts
// companion (storage/chart_companion.h) was written at, and must still be, to be read.
#pragma once

#include <cstdint>

#include "core/base/result.h"
#include "storage/sqlite_connection.h"

namespace reebdex {

// "storage_corrupt" when its row is missing (a file of schema 10 always has it).
Result<std::int64_t> index_generation(SqliteConnection& connection);

}  // namespace reebdex
