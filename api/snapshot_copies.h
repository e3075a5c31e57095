// The temporary copies that POST /v1/snapshot writes beside the index file, named
// ".reebdex-snapshot-PID-N.sqlite3": each is unlinked as soon as it is open for sending, but a
// daemon killed while writing one leaves it (and its journal) behind.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace reebdex {

std::filesystem::path snapshot_copy_path(const std::string& db_path, unsigned number);

// Removes the copies beside `db_path` whose writing process no longer runs; how many files.
std::size_t remove_stale_snapshot_copies(const std::string& db_path);

}  // namespace reebdex
