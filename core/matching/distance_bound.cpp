#include "core/matching/distance_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/matching/model_distance.h"

namespace reebdex {
namespace {

// Relative margin for rounding: the exact distance sums 64 floats, the bound 8 (errors near
// 1e-6 of the value); the margin is ten times that.
constexpr double kRoundingMargin = 1e-5;

// Added in a tree, as the exact distance is, so that the compiler vectorises it.
double block_distance(const SignatureBlocks& a, const SignatureBlocks& b) {
  float part[kSignatureBlocks];
  for (int k = 0; k < kSignatureBlocks; ++k) part[k] = std::abs(a[k] - b[k]);
  for (int width = kSignatureBlocks / 2; width > 0; width /= 2)
    for (int k = 0; k < width; ++k) part[k] += part[k + width];
  return double(part[0]) / kSignatureBlocks;
}

}  // namespace

double DistanceBound::pair_bound(const ChartDescriptor& a, const ChartDescriptor& b) const {
  double d = options_.metric == ChartMetric::attributes_l1
                 ? chart_distance(a, b, options_.metric)  // no samples compared: exact
                 : block_distance(a.blocks, b.blocks);
  if (options_.attribute_weight > 0)
    d += options_.attribute_weight * chart_distance(a, b, ChartMetric::attributes_l1);
  if (options_.area_weighted)
    d *= options_.containment ? double(a.area_ratio) : 0.5 * (double(a.area_ratio) + b.area_ratio);
  return d;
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
  const bool a_smaller = a.size() <= b.size();
  const std::span<const ChartDescriptor> small = a_smaller ? a : b, large = a_smaller ? b : a;
  double sum = 0;
  for (const ChartDescriptor& s : small) {
    double cheapest = std::numeric_limits<double>::infinity();
    for (const ChartDescriptor& l : large)
      cheapest = std::min(cheapest, a_smaller ? pair_bound(s, l) : pair_bound(l, s));
    sum += cheapest;
  }
  // Under containment the model's surplus is free (and only the query's costs).
  if (options_.containment && a_smaller) return sum;
  return sum + cheapest_unmatched(large, large.size() - small.size());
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
