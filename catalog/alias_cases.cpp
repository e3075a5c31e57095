// The alias use cases: point a name at a collection, repoint it (atomically for the searches that
// read through it), list and delete (docs/api.md, Aliases).
#include "catalog/catalog.h"
#include "storage/not_found_errors.h"

namespace reebdex {

Result<AliasInfo> Catalog::put_alias(const std::string& name, const std::string& collection) {
  return index_.put_alias(name, collection);
}

Result<bool> Catalog::delete_alias(const std::string& name) {
  return index_.delete_alias(name);
}

std::map<std::string, std::string> Catalog::aliases() const {
  return index_.snapshot()->aliases;
}

Result<std::string> Catalog::alias(const std::string& name) const {
  const auto snapshot = index_.snapshot();
  const auto found = snapshot->aliases.find(name);
  if (found == snapshot->aliases.end()) return alias_not_found(name);
  return found->second;
}

}  // namespace reebdex
