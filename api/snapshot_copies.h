// The temporary copies that POST /v1/snapshot writes beside the index file, named after it
// (".reebdex-snapshot-INDEX.PID-N.sqlite3", INDEX cut and hashed when long:
// storage/sidecar_name.h): each is unlinked as soon as it is open for sending, but a daemon killed
// while writing one leaves it (and its journal) behind.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace reebdex {

std::filesystem::path snapshot_copy_path(const std::string& db_path, unsigned number);

// Removes the copies of `db_path` left by earlier daemons; call it while holding the index
// file's lock, so that no other daemon is writing one. Copies named by versions before the index
// name was part of the name (".reebdex-snapshot-PID-N.sqlite3") are removed when their process
// no longer runs. How many files were removed.
std::size_t remove_stale_snapshot_copies(const std::string& db_path);

}  // namespace reebdex
