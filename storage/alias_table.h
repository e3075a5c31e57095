// Rows of the aliases table (schema version 5, storage/schema_migrations.cpp): names that point
// at a collection, so that a collection can be rebuilt under another name and swapped in without
// its clients changing a URL (docs/storage.md, Aliases).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "core/base/result.h"
#include "storage/sqlite_connection.h"

namespace reebdex {

// Alias name -> the name of the collection it points at.
Result<std::map<std::string, std::string>> all_aliases(SqliteConnection& connection);
// Inserts or repoints the alias.
Result<bool> write_alias(SqliteConnection& connection, const std::string& name,
                         std::int64_t collection_row);
// Whether there was one to delete.
Result<bool> delete_alias_row(SqliteConnection& connection, const std::string& name);

}  // namespace reebdex
