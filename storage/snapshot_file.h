// A compact binary form of a collection's snapshot in a file beside the index: the alternative
// to loading from SQLite that issue 15 asked to measure (bench-open). Each model is one record,
// id, label, chart counts, spectrum, rigid terms and the charts as ranking holds them (samples in
// their metric's scale, block means), with a CRC-32 over the record checked on reading as the load
// checks each model's rows. Not used to serve: it would be a second copy of the index to keep in
// step with SQLite through crashes and restores (docs/storage.md, Start).
#pragma once

#include <string>

#include "core/base/result.h"
#include "storage/model_pages.h"

namespace reebdex {

Result<std::size_t> write_snapshot_file(const ModelPages& models, const std::string& path);
// "storage_corrupt" for a record whose CRC-32 or length does not hold, or a file of another
// format (an older reebdex's: bench-open writes it again).
Result<ModelPages> read_snapshot_file(const std::string& path);

}  // namespace reebdex
