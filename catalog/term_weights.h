// The weights a collection is ranked with (docs/api.md, Collection settings): its settings' own,
// or under ranking `auto` the rigid weight its term agreement chooses (core/matching/
// term_agreement.h). The agreement costs O(256²) chart assignments (0.1 to 0.5 s), so it is
// measured once and kept per collection: measured again at the first search (or read) once the
// collection's model count has moved by a tenth or more since, or after a reindex; the searches
// in between rank with the kept weight. Measured from a snapshot, it is that snapshot's alone
// (the sample is a stride over the models in id order): deterministic.
#pragma once

#include <cstddef>
#include <cstdint>
#include <future>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "core/matching/term_agreement.h"
#include "storage/model_index.h"

namespace reebdex {

struct TermWeights {
  double rigid_weight = 0, spectral_weight = 0;
  // Under ranking auto: the agreement that chose rigid_weight, and the collection's model count
  // when it was measured.
  std::optional<TermAgreement> agreement;
  std::size_t measured_at_models = 0;
};

// Whether a measurement at `measured` models still stands at `models`: moved by less than 10 %.
bool agreement_still_stands(std::size_t measured, std::size_t models);

// Kept per collection identity; safe to call from any number of threads. One thread measures a
// collection at a time: the others rank with the weight kept meanwhile, or wait for the first.
class TermWeightCache {
 public:
  TermWeights weights(const CollectionSnapshot& collection, int threads);
  // Drops what is kept of a deleted collection (its uid is never another's).
  void forget(const std::string& uid);

 private:
  struct Measure {
    std::int64_t settings_generation = 0;
    TermAgreement agreement;
    double rigid_weight = 0;
    std::size_t models = 0;
  };
  struct Entry {
    std::optional<Measure> kept;
    std::shared_future<Measure> measuring;  // valid while a thread measures
  };
  Measure measure(const CollectionSnapshot& collection, int threads) const;
  Measure measure_or_kept(const CollectionSnapshot& collection, int threads);
  Measure measure_and_keep(const CollectionSnapshot& collection, int threads,
                           std::promise<Measure>& measured);
  static bool stands(const Measure& m, const CollectionSnapshot& collection);

  std::mutex mutex_;
  std::map<std::string, Entry> entries_;  // by collection uid
};

}  // namespace reebdex
