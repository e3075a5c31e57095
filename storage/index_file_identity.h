// What a file is, found without writing a byte of it (docs/storage.md, Opening): a reebdex index
// (marked with PRAGMA application_id), an index written before the mark (version 1 to 3 with
// reebdex's tables), an empty file, or something reebdex must leave alone: another program's
// SQLite database, a newer reebdex's index, a file that is no SQLite database. Reads the main file
// only: a WAL beside it is judged by storage/wal_replay_check.h.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/base/result.h"

namespace reebdex {

// "RBDX", in the header of every file this build writes.
constexpr std::uint32_t kReebdexApplicationId = 0x52424458;

enum class IndexFileKind { empty, reebdex, unmarked_reebdex, newer_reebdex, foreign, not_sqlite };

struct IndexFileIdentity {
  IndexFileKind kind = IndexFileKind::empty;
  int schema_version = 0;
  std::string detail;  // for a refusal: what was found
};

// `start`: the file's first 100 bytes (or all of it, when shorter), read under its lock. Opens the
// file, when it must look at its tables, read-only and immutable (SQLite writes nothing then, not
// even a -shm file).
Result<IndexFileIdentity> identify_index_file(const std::string& path, const std::string& start);

// Why the file is not opened ("storage_foreign", "storage_corrupt" for a newer schema), or none.
std::optional<Error> refusal_of(const IndexFileIdentity& identity, const std::string& path);

}  // namespace reebdex
