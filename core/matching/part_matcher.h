// Partial similarity's sub-graph matching (docs/matching.md, Partial similarity): how well a
// model contains a query that is a part (a hand, a head). Each query chart is matched with a model
// chart of its type, or left over; matched query charts that touch (their arcs share a Reeb graph
// node) must go to model charts that touch, so the matched model charts are a connected piece of
// the model's Reeb graph wherever the query's matched charts are connected, with the query's
// adjacency. Disks around minima of f (the tips) are compared as pieces (piece_distance): in a
// part, a tip's chart can stop short of the same tip's chart in the whole.
#pragma once

#include <cstddef>
#include <vector>

#include "core/matching/chart_set.h"
#include "core/matching/distance_options.h"

namespace reebdex {

// Search nodes one match may visit; the first descent (each chart to its cheapest allowed model
// chart) is always complete, and the search keeps the best match found within the budget.
constexpr int kPartSearchBudget = 4096;

// Reusable (one per thread): keeps its tables between calls.
class PartMatcher {
 public:
  explicit PartMatcher(ModelDistanceOptions options) : options_(options) {}

  // A pair costs its distance times the query chart's area ratio (area weighting on), a query
  // chart left over its unmatched cost; the model's other charts are free. Models without their
  // charts' nodes (stored before they were) are matched without the adjacency constraint.
  double match(const ChartSet& query, const ChartSet& model, std::vector<ChartMatch>* matches);

 private:
  void collect(const ChartSet& query, const ChartSet& model);
  void price_pairs();
  void order_query();
  void search(std::size_t position, double cost);
  bool allowed(std::size_t position, int model_chart) const;

  ModelDistanceOptions options_;
  std::vector<const ChartDescriptor*> query_, model_;
  std::vector<ChartGroup> query_group_, model_group_;
  std::vector<double> cost_;   // query x model, by query chart
  std::vector<double> price_;  // a query chart left over
  std::vector<char> touch_;    // model x model
  bool adjacency_ = true;
  // The search, over query charts in `order_` (breadth first over touching charts).
  std::vector<int> order_, by_area_;
  std::vector<char> placed_;
  std::vector<std::vector<int>> candidates_;          // per position: model charts, cheapest first
  std::vector<std::vector<int>> earlier_neighbours_;  // per position: touching earlier positions
  std::vector<double> rest_bound_;                    // per position: least cost of the rest
  std::vector<int> current_, best_;                   // per position: model chart or -1
  std::vector<char> used_;
  double best_cost_ = 0;
  int budget_ = 0;
};

}  // namespace reebdex
