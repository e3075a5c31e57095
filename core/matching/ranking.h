// Ranking a query's charts against a collection (docs/matching.md, Ranking): exact, spread over
// threads, deterministic on ties (equal distances rank by collection index). It filters and
// refines: every model gets the bound of its summary (summary_bound.h), those it cannot exclude
// the block bound (distance_bound.h), and only those whose bounds are not above the k-th best
// found so far get the full assignment; the answer is that of the exhaustive scan, bit for bit.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/matching/chart_set_pages.h"
#include "core/matching/model_distance.h"

namespace reebdex {

struct RankedModel {
  int index = 0;  // position in the collection
  double distance = 0;
  double rcu = 0, spectral = 0, rigid = 0;  // the parts of the distance (ModelDistance)
  std::vector<ChartMatch> matches;
};

// How much of a collection a ranking matched in full.
struct RankingWork {
  std::size_t models = 0;           // ranked (admitted), each bounded by its summary
  std::size_t refined = 0;          // given the full assignment
  std::size_t past_summary = 0;     // not excluded by their summaries' bound
  std::size_t matched_at_once = 0;  // of those refined: matched as soon as they were bounded
  std::size_t unbounded = 0;        // of those: matched without their block bound
                                    // (block_bound_yield.h)
};

// The k nearest models with their chart matches. threads = 0 uses the machine's cores; small
// collections are ranked on the calling thread, where starting threads would cost more.
// `admitted`, when not empty, has one entry a model: only those with a non-zero entry are ranked
// (a search's filters, applied before the top k so that the answer stays exact).
std::vector<RankedModel> rank_models(const ChartSet& query, const ChartSetPages& models, int k,
                                     const ModelDistanceOptions& options = {}, int threads = 0,
                                     RankingWork* work = nullptr,
                                     std::span<const std::uint8_t> admitted = {});
// The same answer by the full assignment against every model: the reference of the tests and
// benchmarks.
std::vector<RankedModel> rank_models_exhaustive(const ChartSet& query, const ChartSetPages& models,
                                                int k, const ModelDistanceOptions& options = {},
                                                int threads = 0,
                                                std::span<const std::uint8_t> admitted = {});

// The distance from the query to every model, in collection order.
std::vector<double> distances_to_all(const ChartSet& query, const ChartSetPages& models,
                                     const ModelDistanceOptions& options = {}, int threads = 0);

}  // namespace reebdex
