// Copy-on-write edits of published snapshots: each returns a new snapshot and leaves its input
// untouched (readers may hold it). An index edit reuses every other collection's shared_ptr; a
// collection edit copies the one page of models it changes (storage/model_pages.h). Models stay
// in external-id order (bytewise), collections in name order, so an edited snapshot holds what
// one loaded afresh holds (perhaps cut into other pages).
#pragma once

#include <memory>
#include <string>

#include "storage/model_index.h"

namespace reebdex {

// Inserts the model, or replaces the one with the same id.
std::shared_ptr<const CollectionSnapshot> collection_with_model(const CollectionSnapshot& before,
                                                                const std::string& id,
                                                                const std::string& label,
                                                                ChartSet charts,
                                                                SharedPayload payload = nullptr);
std::shared_ptr<const CollectionSnapshot> collection_without_model(const CollectionSnapshot& before,
                                                                   const std::string& id);

// Inserts the collection, or replaces the one with the same name.
std::shared_ptr<const IndexSnapshot> index_with_collection(
    const IndexSnapshot& before, std::shared_ptr<const CollectionSnapshot> collection);
std::shared_ptr<const IndexSnapshot> index_without_collection(const IndexSnapshot& before,
                                                              const std::string& name);

// The alias set (or repointed) or removed; every collection shared.
std::shared_ptr<const IndexSnapshot> index_with_alias(const IndexSnapshot& before,
                                                      const std::string& name,
                                                      const std::string& collection);
std::shared_ptr<const IndexSnapshot> index_without_alias(const IndexSnapshot& before,
                                                         const std::string& name);

}  // namespace reebdex
