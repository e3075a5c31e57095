#include "catalog/term_weights.h"

namespace reebdex {

bool agreement_still_stands(std::size_t measured, std::size_t models) {
  const std::size_t moved = models > measured ? models - measured : measured - models;
  return moved == 0 || moved * 10 < measured;
}

bool TermWeightCache::stands(const Measure& m, const CollectionSnapshot& collection) {
  return m.settings_generation == collection.settings_generation &&
         agreement_still_stands(m.models, collection.models.size());
}

TermWeightCache::Measure TermWeightCache::measure(const CollectionSnapshot& collection,
                                                  int threads) const {
  std::vector<const ChartSet*> sample;
  for (std::size_t at : agreement_sample(collection.models.size()))
    sample.push_back(&collection.models.charts(at));
  Measure m;
  m.settings_generation = collection.settings_generation;
  m.agreement = term_agreement(sample, collection.settings.distance, threads);
  m.rigid_weight = automatic_rigid_weight(m.agreement);
  m.models = collection.models.size();
  return m;
}

TermWeightCache::Measure TermWeightCache::measure_or_kept(const CollectionSnapshot& collection,
                                                          int threads) {
  for (;;) {
    std::shared_future<Measure> waited;
    std::promise<Measure> measured;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      Entry& entry = entries_[collection.uid];
      // A kept weight of these settings is used while another thread measures anew.
      if (entry.kept && (stands(*entry.kept, collection) ||
                         (entry.measuring.valid() &&
                          entry.kept->settings_generation == collection.settings_generation)))
        return *entry.kept;
      if (entry.measuring.valid())
        waited = entry.measuring;
      else
        entry.measuring = measured.get_future().share();
    }
    if (!waited.valid()) return measure_and_keep(collection, threads, measured);
    // Measured for an older snapshot (a reindex meanwhile): measured again for this one.
    if (Measure m = waited.get(); m.settings_generation == collection.settings_generation) return m;
  }
}

TermWeightCache::Measure TermWeightCache::measure_and_keep(const CollectionSnapshot& collection,
                                                           int threads,
                                                           std::promise<Measure>& measured) {
  Measure m;
  try {
    m = measure(collection, threads);
  } catch (...) {  // out of memory: the waiters fail as this search does
    std::lock_guard<std::mutex> lock(mutex_);
    if (const auto found = entries_.find(collection.uid); found != entries_.end())
      found->second.measuring = {};
    measured.set_exception(std::current_exception());
    throw;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  measured.set_value(m);
  // A collection deleted meanwhile keeps no entry; a search that still held a snapshot from
  // before a reindex does not replace the newer settings' weight.
  const auto found = entries_.find(collection.uid);
  if (found == entries_.end()) return m;
  Entry& entry = found->second;
  entry.measuring = {};
  if (!entry.kept || m.settings_generation >= entry.kept->settings_generation) entry.kept = m;
  return m;
}

void TermWeightCache::forget(const std::string& uid) {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.erase(uid);
}

TermWeights TermWeightCache::weights(const CollectionSnapshot& collection, int threads) {
  const ModelDistanceOptions& distance = collection.settings.distance;
  TermWeights out{distance.rigid_weight, distance.spectral_weight, std::nullopt, 0};
  if (!collection.settings.automatic_rigid_weight) return out;
  const Measure m = measure_or_kept(collection, threads);
  out.rigid_weight = m.rigid_weight;
  out.agreement = m.agreement;
  out.measured_at_models = m.models;
  return out;
}

}  // namespace reebdex
