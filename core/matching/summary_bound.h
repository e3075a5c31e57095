// The first stage of ranking (docs/matching.md, Ranking): from a model's summary alone
// (summary_columns.h), a lower bound of its distance to the query, for a whole page of models at
// once. It feeds DistanceBound (distance_bound.h), which only the models it cannot exclude reach.
//
// Each term gets its own bound, and the distance's fusion of them is taken, since it grows with
// each term (in logarithms, so that the geometric mean becomes a weighted sum):
// - the spectral term is exact over the first kSummaryEigenvalues eigenvalues;
// - the rigid term takes, for each pairing of cylinders, the difference of the maps' part sums
//   (|sum a - sum b| <= sum |a - b| over each part), or the largest difference of the query's and
//   the model's distances to a pivot (the triangle inequality), whichever is more;
// - the charts: every query chart pays at least the least of its unmatched cost and a pair with
//   the nearest mean of the model's group (a chart distance is at least the difference of the
//   means, the pair's area weight at least the group's smallest), and the model's surplus charts
//   their smallest unmatched cost.
// A model whose summary lacks a term the distance uses gets -infinity (it is bounded later).
#pragma once

#include <span>
#include <vector>

#include "core/matching/model_distance.h"
#include "core/matching/summary_columns.h"

namespace reebdex {

// What the query brings to the bound, and how the terms fuse: computed once per query.
struct SummaryQuery {
  enum class Term { unused, bounded, none };  // none: the distance leaves the term out
  Term spectrum = Term::unused, rigid = Term::unused;
  bool charts = false;
  // The fusion's logarithmic weights: log d = charts * log rcu + spectral * log S + rigid * log R.
  float charts_weight = 0, spectral_weight = 0, rigid_weight = 0;

  int eigenvalues = 0;  // terms of the query's log spectrum compared (up to kSummaryEigenvalues)
  bool spectral_l1 = false;
  float log_spectrum[kSummaryEigenvalues] = {};
  float rigid_parts[kSummaryRigidParts] = {};
  // The pivots whose columns a page's summary has, and the query's rigid distance to each.
  const RigidPivots* pivots = nullptr;
  int pivot_count = 0;
  float pivot_distances[kSummaryPivots] = {};

  struct Chart {
    float mean, area, unmatched, margin;
  };
  std::vector<Chart> groups[2];  // annuli, disks
  // A pair's area weight: (area + the model group's smallest) * pair_area_share, or the query
  // chart's area alone under containment; 1 without area weighting.
  bool area_weighted = true, containment = false, chart_means = true;
  // A model's surplus chart costs at least this times the group's smallest area (or this).
  float surplus_price = 0;
  bool normalise = false;
  float query_charts = 0;
};

SummaryQuery summary_query(const ChartSet& query, const ModelDistanceOptions& options);
// The same query for pages whose summaries have the pivot columns of `pivots` (null: none).
SummaryQuery with_pivots(SummaryQuery q, const ChartSet& query, const RigidPivots* pivots);
// How many of q's pivot distances bound the models of `columns`: none when their pivot columns are
// of other pivots (or absent), whose distances the query's cannot be compared with.
inline int shared_pivot_count(const SummaryQuery& q, const SummaryColumns& columns) {
  return q.pivots == columns.pivots() ? q.pivot_count : 0;
}

// log of a lower bound of each model's distance, columns.size() of them: Highway's vectors on the
// machine's widest target (summary_bound_kernel.cpp).
void summary_log_bounds(const SummaryQuery& query, const SummaryColumns& columns,
                        std::span<float> out);
// The same bound by plain loops, which the compiler vectorises as it can: the reference of the
// tests and of the benchmark that chose Highway (docs/benchmarks.md).
void summary_log_bounds_plain(const SummaryQuery& query, const SummaryColumns& columns,
                              std::span<float> out);
// The Highway target the kernel runs on here ("AVX3", "AVX2", ...).
const char* summary_bound_target();

}  // namespace reebdex
