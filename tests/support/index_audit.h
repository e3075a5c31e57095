// What an index file holds, read with raw SQLite (the unix VFS), independently of storage/: its
// integrity, its models by collection, and every half-written model. The file is copied first
// (with its -wal), so that a file another process holds can be audited, and so that the WAL
// recovery a crashed file needs happens on the copy and leaves the original to its owner.
//
// A model is whole when (storage/schema_migrations.cpp, version 1) its `models` row belongs to
// an existing collection, has a non-empty mesh BLOB and a positive mesh_size, and has chart rows
// numbered 0..n-1 with n >= 1 (every analysis has at least one chart). Anything else, or a chart
// row whose model row does not exist, is half-written. (That the mesh decompresses to bytes
// whose SHA-256 is content_hash is checked by the tests through the code that reads it.)
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace reebdex::testing {

struct IndexAudit {
  std::string error;                                    // why the file could not be read
  std::string integrity;                                // PRAGMA integrity_check's rows
  int foreign_key_problems = 0;                         // rows of PRAGMA foreign_key_check
  std::vector<std::string> half_written;                // "collection/id: what is wrong"
  std::map<std::string, std::set<std::string>> models;  // collection -> model ids
  std::map<std::string, int> charts;                    // "collection/id" -> chart rows
};

// Audits a copy of `path` (and `path`-wal) made at `scratch` (removed afterwards).
IndexAudit audit_index_file(const std::string& path, const std::string& scratch);

}  // namespace reebdex::testing
