// The writes of aliases, run inside a transaction the caller commits (as storage/index_writes.h):
// each changes the aliases table and returns the snapshot to publish once COMMIT has succeeded,
// so that every reader sees an alias point at one collection or the other, never at neither.
#pragma once

#include <string>

#include "core/base/result.h"
#include "storage/index_writes.h"

namespace reebdex {

// "collection_not_found" for a missing target, "name_in_use" for an alias named as a collection.
Result<WriteOutcome<AliasInfo>> put_alias_write(SqliteConnection& connection,
                                                const IndexSnapshot& current,
                                                const std::string& name,
                                                const std::string& collection);
// "alias_not_found" when there is none.
Result<WriteOutcome<bool>> delete_alias_write(SqliteConnection& connection,
                                              const IndexSnapshot& current,
                                              const std::string& name);

}  // namespace reebdex
