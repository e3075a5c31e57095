// A lower bound of a model distance at a fraction of its cost, for ranking that filters and
// refines (docs/matching.md, Pruned ranking; Seidl and Kriegel's optimal multi-step k-nearest
// neighbour search): only models whose bound is below the k-th best distance found so far get
// the full assignment.
//
// The bound relaxes the assignment as the relaxed word mover's distance does: each chart of the
// smaller side pays its cheapest pair, ignoring that two of them may want the same partner, and
// the larger side's surplus pays the cheapest unmatched prices. A pair's signature distance is
// bounded by the distance between block means of the samples (|mean of a - b| <= mean of
// |a - b| on each block); the attributes and the spectral part are exact.
#pragma once

#include <span>
#include <vector>

#include "core/matching/chart_set.h"
#include "core/matching/model_distance.h"

namespace reebdex {

class DistanceBound {
 public:
  explicit DistanceBound(ModelDistanceOptions options) : options_(options) {}

  // Never above ModelMatcher(options).distance(query, model): rounding is allowed for with a
  // margin far wider than the float sums' error.
  double operator()(const ChartSet& query, const ChartSet& model);
  // The same given the pair's shape_terms (model_distance.h): only the charts are bounded.
  double operator()(const ChartSet& query, const ChartSet& model, const ShapeTerms& terms);

 private:
  double charts_bound(const ChartSet& query, const ChartSet& model);
  double group_bound(std::span<const ChartDescriptor> a, std::span<const ChartDescriptor> b);
  // costs_[i * b.size() + j]: the bound of a[i]'s cost against b[j] (a the query's charts).
  void pair_bounds(std::span<const ChartDescriptor> a, std::span<const ChartDescriptor> b);
  // The `count` smallest unmatched costs of `charts`, summed.
  double cheapest_unmatched(std::span<const ChartDescriptor> charts, std::size_t count);

  ModelDistanceOptions options_;
  std::vector<double> costs_;      // the pair bounds of one chart type
  std::vector<double> unmatched_;  // of the larger side
};

}  // namespace reebdex
