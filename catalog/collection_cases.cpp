// The collection use cases: create (with settings), open-or-create (the command line's index),
// list, read with chart counts, delete.
#include "catalog/catalog.h"
#include "storage/not_found_errors.h"

namespace reebdex {
namespace {

Result<CollectionSettings> settings_with(const CollectionSettings& base,
                                         const SettingTexts& changes) {
  CollectionSettings settings = base;
  if (auto refused = set_settings(settings, changes)) return *refused;
  settings.signature_version = kSignatureVersion;
  return settings;
}

}  // namespace

Result<CollectionInfo> Catalog::create_collection(const std::string& name,
                                                  const SettingTexts& settings) {
  Result<CollectionSettings> chosen = settings_with(options.defaults, settings);
  if (!chosen) return chosen.error();
  return index_.create_collection(name, *chosen);
}

Result<CollectionInfo> Catalog::open_or_create_collection(const std::string& name,
                                                          const SettingTexts& settings) {
  Result<CollectionInfo> existing = index_.collection(name);
  if (!existing) {
    if (existing.error().code != "collection_not_found") return existing.error();
    return create_collection(name, settings);
  }
  Result<CollectionSettings> wanted = settings_with(existing->settings, settings);
  if (!wanted) return wanted.error();
  for (const std::string& differing : differing_settings(*wanted, existing->settings)) {
    if (differing == "signature_version") continue;
    return make_error("settings_differ",
                      "collection " + name + " has " + differing + " = " +
                          setting_text(existing->settings, differing) +
                          "; a collection's settings change only by reindexing it (reebdex "
                          "reindex --collection " +
                          name + " --set " + differing + "=VALUE)");
  }
  return existing;
}

Result<std::vector<CollectionInfo>> Catalog::collections() {
  return index_.collections();
}

Result<CollectionView> Catalog::collection(const std::string& alias_or_name) {
  const std::string name = resolved(alias_or_name);  // an alias reads its collection
  Result<CollectionInfo> info = index_.collection(name);
  if (!info) return info.error();
  CollectionView view;
  view.info = std::move(*info);
  if (const auto c = index_.snapshot()->find(name)) {
    view.disks = c->models.disk_count();
    view.annuli = c->models.annulus_count();
    view.damaged = c->damage_count();
    view.damaged_models = c->damaged;
    view.weights = term_weights_.weights(*c, options.searches.threads);
  }
  return view;
}

Result<bool> Catalog::delete_collection(const std::string& name) {
  const auto before = index_.snapshot()->find(name);
  Result<bool> deleted = index_.delete_collection(name);
  if (deleted && before) term_weights_.forget(before->uid);
  return deleted;
}

Result<std::shared_ptr<const CollectionSnapshot>> Catalog::published(
    const std::string& name) const {
  if (auto collection = index_.snapshot()->find(name)) return collection;
  return collection_not_found(name);
}

std::string Catalog::resolved(const std::string& name) const {
  return index_.snapshot()->resolve(name);
}

std::optional<Error> Catalog::check_collection(const std::string& name) const {
  auto collection = published(resolved(name));
  if (collection) return std::nullopt;
  return collection.error();
}

}  // namespace reebdex
