// Ranking a query's charts against a collection (docs/matching.md, Ranking): an exact scan,
// spread over threads, deterministic on ties (equal distances rank by collection index).
#pragma once

#include <span>
#include <vector>

#include "core/matching/model_distance.h"

namespace reebdex {

struct RankedModel {
  int index = 0;  // position in the collection
  double distance = 0;
  double rcu = 0, spectral = 0;  // the parts of the distance (ModelDistance)
  std::vector<ChartMatch> matches;
};

// The k nearest models with their chart matches. threads = 0 uses the machine's cores; small
// collections are ranked on the calling thread, where starting threads would cost more.
std::vector<RankedModel> rank_models(const ChartSet& query, std::span<const ChartSet> models, int k,
                                     const ModelDistanceOptions& options = {}, int threads = 0);

// The distance from the query to every model, in collection order.
std::vector<double> distances_to_all(const ChartSet& query, std::span<const ChartSet> models,
                                     const ModelDistanceOptions& options = {}, int threads = 0);

}  // namespace reebdex
