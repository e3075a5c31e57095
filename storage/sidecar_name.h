// Names of the files reebdex makes beside an index file (a restore's copy and the file it
// replaces, a snapshot copy): built from the index's own file name, which may already be close
// to the file system's limit of 255 bytes a name. The index's name is kept whole when it leaves
// room for reebdex's longest addition plus SQLite's own ("-journal"); a longer one is cut, with a
// hash of the whole name after the cut, so two long names in one folder stay apart.
#pragma once

#include <cstddef>
#include <string>

namespace reebdex {

// The part of `file_name` (a name, not a path) that names its sidecars: `file_name` itself, or
// at most kSidecarStemBytes of it ending in "~" and 16 hex digits of its SHA-256.
std::string sidecar_stem(const std::string& file_name);

// Enough for 255-byte names with reebdex's longest addition (".reebdex-snapshot-" and
// ".PID-N.sqlite3", about 50 bytes) and SQLite's "-journal".
constexpr std::size_t kSidecarStemBytes = 190;

}  // namespace reebdex
