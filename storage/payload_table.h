// Reading and writing rows of the payloads table (see schema_migrations.cpp): each model's payload
// (storage/model_payload.h) as its compact JSON text. A model without one has no row.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/base/result.h"
#include "storage/model_payload.h"
#include "storage/sqlite_connection.h"

namespace reebdex {

// Replaces the model's payload; null deletes its row.
Result<bool> write_payload(SqliteConnection& connection, std::int64_t model_row,
                           const SharedPayload& payload);

// The model's payload as stored (null: none). "model_damaged" for text that is no payload.
Result<SharedPayload> read_payload(SqliteConnection& connection, std::int64_t model_row);

}  // namespace reebdex
