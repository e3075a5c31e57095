#include "storage/snapshot_edits.h"

#include <algorithm>

namespace reebdex {
namespace {

std::size_t collection_position(const IndexSnapshot& s, const std::string& name) {
  const auto at = std::lower_bound(s.collections.begin(), s.collections.end(), name,
                                   [](const std::shared_ptr<const CollectionSnapshot>& c,
                                      const std::string& n) { return c->name < n; });
  return std::size_t(at - s.collections.begin());
}

// A copy of `v` with `value` at `position`, either replacing the element there or inserted
// before it; copied once, into a vector of the final size.
template <class T>
std::vector<T> copy_with(const std::vector<T>& v, std::size_t position, bool replace, T value) {
  std::vector<T> out;
  out.reserve(v.size() + (replace ? 0 : 1));
  out.insert(out.end(), v.begin(), v.begin() + std::ptrdiff_t(position));
  out.push_back(std::move(value));
  out.insert(out.end(), v.begin() + std::ptrdiff_t(position + (replace ? 1 : 0)), v.end());
  return out;
}

template <class T>
std::vector<T> copy_without(const std::vector<T>& v, std::size_t position) {
  std::vector<T> out;
  out.reserve(v.size() - 1);
  out.insert(out.end(), v.begin(), v.begin() + std::ptrdiff_t(position));
  out.insert(out.end(), v.begin() + std::ptrdiff_t(position + 1), v.end());
  return out;
}

// The collection's name, settings and damage record, without models; the model `id` is no
// longer damaged (it has just been written or deleted).
std::shared_ptr<CollectionSnapshot> shell_of(const CollectionSnapshot& before,
                                             const std::string& id) {
  auto after = std::make_shared<CollectionSnapshot>();
  after->name = before.name;
  after->uid = before.uid;
  after->settings = before.settings;
  after->settings_generation = before.settings_generation;
  after->lost_models = before.lost_models;
  for (const DamagedModel& d : before.damaged)
    if (d.id != id) after->damaged.push_back(d);
  return after;
}

}  // namespace

std::shared_ptr<const CollectionSnapshot> collection_with_model(const CollectionSnapshot& before,
                                                                const std::string& id,
                                                                const std::string& label,
                                                                ChartSet charts,
                                                                SharedPayload payload) {
  auto after = shell_of(before, id);
  after->models = before.models.with(id, label, std::move(charts), std::move(payload));
  return after;
}

std::shared_ptr<const CollectionSnapshot> collection_without_model(const CollectionSnapshot& before,
                                                                   const std::string& id) {
  auto after = shell_of(before, id);
  after->models = before.models.without(id);
  return after;
}

std::shared_ptr<const IndexSnapshot> index_with_collection(
    const IndexSnapshot& before, std::shared_ptr<const CollectionSnapshot> collection) {
  const std::size_t at = collection_position(before, collection->name);
  const bool replace =
      at < before.collections.size() && before.collections[at]->name == collection->name;
  auto after = std::make_shared<IndexSnapshot>();
  after->collections = copy_with(before.collections, at, replace, std::move(collection));
  after->aliases = before.aliases;
  return after;
}

std::shared_ptr<const IndexSnapshot> index_without_collection(const IndexSnapshot& before,
                                                              const std::string& name) {
  const std::size_t at = collection_position(before, name);
  auto after = std::make_shared<IndexSnapshot>();
  after->aliases = before.aliases;
  if (at == before.collections.size() || before.collections[at]->name != name) {
    after->collections = before.collections;
  } else {
    after->collections = copy_without(before.collections, at);
  }
  return after;
}

std::shared_ptr<const IndexSnapshot> index_with_alias(const IndexSnapshot& before,
                                                      const std::string& name,
                                                      const std::string& collection) {
  auto after = std::make_shared<IndexSnapshot>(before);  // shares every collection
  after->aliases[name] = collection;
  return after;
}

std::shared_ptr<const IndexSnapshot> index_without_alias(const IndexSnapshot& before,
                                                         const std::string& name) {
  auto after = std::make_shared<IndexSnapshot>(before);
  after->aliases.erase(name);
  return after;
}

}  // namespace reebdex
