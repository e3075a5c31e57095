#include "storage/alias_writes.h"

#include "storage/alias_table.h"
#include "storage/collection_table.h"
#include "storage/not_found_errors.h"
#include "storage/snapshot_edits.h"

namespace reebdex {

Result<WriteOutcome<AliasInfo>> put_alias_write(SqliteConnection& connection,
                                                const IndexSnapshot& current,
                                                const std::string& name,
                                                const std::string& collection) {
  Result<std::optional<CollectionRow>> named =
      find_collection(connection, name, ModelCount::skipped);
  if (!named) return named.error();
  if (*named)
    return make_error("name_in_use", name + " is a collection: an alias cannot take its name");
  Result<CollectionRow> target = existing_collection(connection, collection, ModelCount::skipped);
  if (!target) return target.error();
  if (Result<bool> written = write_alias(connection, name, target->row); !written)
    return written.error();
  AliasInfo info{name, collection, current.aliases.count(name) == 0};
  return WriteOutcome<AliasInfo>{std::move(info), index_with_alias(current, name, collection)};
}

Result<WriteOutcome<bool>> delete_alias_write(SqliteConnection& connection,
                                              const IndexSnapshot& current,
                                              const std::string& name) {
  Result<bool> deleted = delete_alias_row(connection, name);
  if (!deleted) return deleted.error();
  if (!*deleted) return alias_not_found(name);
  return WriteOutcome<bool>{true, index_without_alias(current, name)};
}

}  // namespace reebdex
