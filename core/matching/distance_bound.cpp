#include "core/matching/distance_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/matching/block_distances.h"
#include "core/matching/model_distance.h"

namespace reebdex {
namespace {

// Relative margin for rounding: the exact distance sums 64 floats, the bound 8 (errors near
// 1e-6 of the value); the margin is ten times that.
constexpr double kRoundingMargin = 1e-5;

}  // namespace

void DistanceBound::pair_bounds(std::span<const ChartDescriptor> a,
                                std::span<const ChartDescriptor> b) {
  const std::size_t cols = b.size();
  costs_.resize(a.size() * cols);
  const bool samples = options_.metric != ChartMetric::attributes_l1;
  if (samples) block_distances(a, b, costs_);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < cols; ++j) {
      // The attributes' distance has no samples to bound: it is exact.
      double d = samples ? costs_[i * cols + j] : chart_distance(a[i], b[j], options_.metric);
      if (options_.attribute_weight > 0)
        d += options_.attribute_weight * chart_distance(a[i], b[j], ChartMetric::attributes_l1);
      if (options_.area_weighted)
        d *= options_.containment ? double(a[i].area_ratio)
                                  : 0.5 * (double(a[i].area_ratio) + b[j].area_ratio);
      costs_[i * cols + j] = d;
    }
}

double DistanceBound::cheapest_unmatched(std::span<const ChartDescriptor> charts,
                                         std::size_t count) {
  if (count == 0) return 0;
  unmatched_.clear();
  for (const ChartDescriptor& c : charts) unmatched_.push_back(unmatched_chart_cost(c, options_));
  std::nth_element(unmatched_.begin(), unmatched_.begin() + std::ptrdiff_t(count - 1),
                   unmatched_.end());
  double sum = 0;
  for (std::size_t i = 0; i < count; ++i) sum += unmatched_[i];
  return sum;
}

// Every chart of the smaller side is matched (the assignment pairs min(rows, cols) charts) and
// pays at least its cheapest pair; the larger side's surplus is left over.
double DistanceBound::group_bound(std::span<const ChartDescriptor> a,
                                  std::span<const ChartDescriptor> b) {
  const std::size_t rows = a.size(), cols = b.size();
  const bool a_smaller = rows <= cols;
  pair_bounds(a, b);
  double sum = 0;
  if (a_smaller) {
    for (std::size_t i = 0; i < rows; ++i) {
      double cheapest = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < cols; ++j) cheapest = std::min(cheapest, costs_[i * cols + j]);
      sum += cheapest;
    }
  } else {
    for (std::size_t j = 0; j < cols; ++j) {
      double cheapest = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < rows; ++i) cheapest = std::min(cheapest, costs_[i * cols + j]);
      sum += cheapest;
    }
  }
  // Under containment the model's surplus is free (and only the query's costs).
  if (options_.containment && a_smaller) return sum;
  const std::span<const ChartDescriptor> large = a_smaller ? b : a;
  return sum + cheapest_unmatched(large, large.size() - std::min(rows, cols));
}

double DistanceBound::charts_bound(const ChartSet& query, const ChartSet& model) {
  // The sub-graph matching compares tips as pieces, which the block means do not bound: every
  // model is refined (partial search is an exhaustive scan).
  if (options_.part_matching()) return 0;
  double sum = group_bound(query.annuli, model.annuli);
  if (options_.split_disks_by_extremum) {
    const std::span<const ChartDescriptor> a(query.disks), b(model.disks);
    sum += group_bound(a.first(query.minimum_disks), b.first(model.minimum_disks)) +
           group_bound(a.subspan(query.minimum_disks), b.subspan(model.minimum_disks));
  } else {
    sum += group_bound(query.disks, model.disks);
  }
  const double charts = double(std::max(query.size(), model.size()));
  if (options_.normalise_by_charts && charts > 0) sum /= charts;
  return sum * (1 - kRoundingMargin);
}

// The spectral and rigid parts are exact (and cheap); the charts' is bounded. The fusion grows
// with its chart part, so the fused bound is the fusion of the chart bound.
double DistanceBound::operator()(const ChartSet& query, const ChartSet& model) {
  return (*this)(query, model, shape_terms(query, model, options_));
}

double DistanceBound::operator()(const ChartSet& query, const ChartSet& model,
                                 const ShapeTerms& terms) {
  const double rcu = uses_charts(options_) ? charts_bound(query, model) : 0.0;
  return method_distance(options_, rcu, terms.spectral, terms.rigid);
}

}  // namespace reebdex
