#include <algorithm>

#include "storage/model_index.h"

namespace reebdex {

std::shared_ptr<const CollectionSnapshot> IndexSnapshot::find(const std::string& name) const {
  const auto at = std::lower_bound(collections.begin(), collections.end(), name,
                                   [](const std::shared_ptr<const CollectionSnapshot>& c,
                                      const std::string& n) { return c->name < n; });
  if (at == collections.end() || (*at)->name != name) return nullptr;
  return *at;
}

const std::string& IndexSnapshot::resolve(const std::string& name) const {
  const auto alias = aliases.find(name);
  return alias == aliases.end() ? name : alias->second;
}

CollectionVersion version_of(const CollectionSnapshot& collection) {
  return {collection.uid, collection.settings_generation};
}

}  // namespace reebdex
