// Partial similarity's sub-graph matching (docs/matching.md, Partial similarity): how well a
// model contains a query that is a part (a hand, a head). Each query chart is matched with a model
// chart of its type, or left over; matched query charts that touch (their arcs share a Reeb graph
// node) must go to model charts that touch, so the matched model charts are a connected piece of
// the model's Reeb graph wherever the query's matched charts are connected, with the query's
// adjacency. Disks around minima of f (the tips) are compared as pieces (piece_distance): in a
// part, a tip's chart can stop short of the same tip's chart in the whole.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "core/base/result.h"
#include "core/matching/chart_set.h"
#include "core/matching/distance_options.h"

namespace reebdex {

// Search nodes one match may visit; the first descent (each chart to its cheapest allowed model
// chart) is always complete, and the search keeps the best match found within the budget. 512
// and 4,096 give the same scores on the TOSCA parts.
constexpr int kPartSearchBudget = 512;
// The most charts a partial query may have: its preparation is quadratic in them and each model
// costs their number times the model's (a part with more is not a part of anything here).
constexpr std::size_t kMaxPartCharts = 64;
// When the charts away from the cut cover less than this share of the part (a flat sheet, a strip:
// the cap's fan crosses every level of f), none is left out: it is matched whole, rather than
// scored 0 against every model with nothing matched. Low, since a part with little left away from
// its cut is still best judged by that little: on the TOSCA parts 0.3 cost 2.4 points of NN,
// 0.1 0.3 points, 0.05 none.
constexpr double kLeastShareAwayFromCut = 0.05;

// "part_too_complex" for a query of more than kMaxPartCharts charts.
std::optional<Error> part_query_error(const ChartSet& query);

// Reusable (one per thread): keeps its tables between calls, and what it made of the query while
// the same query is asked against model after model (a query must not change in place between
// calls of one matcher: a ranking keeps its query as it is).
class PartMatcher {
 public:
  explicit PartMatcher(ModelDistanceOptions options) : options_(options) {}

  // A pair costs its distance times the query chart's area ratio (area weighting on), a query
  // chart left over its unmatched cost; the model's other charts are free. Models without their
  // charts' nodes (stored before they were) are matched without the adjacency constraint.
  double match(const ChartSet& query, const ChartSet& model, std::vector<ChartMatch>* matches);

 private:
  // Which query the tables below were made for.
  struct QueryKey {
    const ChartSet* set = nullptr;
    const ChartDescriptor *disks = nullptr, *annuli = nullptr;
    std::size_t disk_count = 0, annulus_count = 0;
    bool operator==(const QueryKey&) const = default;
  };

  void prepare_query(const ChartSet& query);
  void collect_model(const ChartSet& model);
  void price_pairs();
  void place_candidates();
  void search(std::size_t position, double cost);
  bool allowed(std::size_t position, int model_chart) const;

  ModelDistanceOptions options_;
  // The query, made once: its charts in search order (breadth first over touching charts from
  // the largest) and, per position, the earlier positions that touch it.
  QueryKey prepared_{};
  std::vector<const ChartDescriptor*> query_;
  std::vector<ChartGroup> query_group_;
  std::vector<std::vector<int>> earlier_neighbours_;
  bool query_has_nodes_ = false;
  // The model, per call.
  std::vector<const ChartDescriptor*> model_;
  std::vector<ChartGroup> model_group_;
  bool use_adjacency_ = true;
  std::vector<double> cost_;                  // query position x model chart
  std::vector<double> price_;                 // a query chart left over, per position
  std::vector<std::vector<int>> candidates_;  // per position: model charts, cheapest first
  std::vector<double> rest_bound_;            // per position: least cost of the rest
  std::vector<int> current_, best_;           // per position: model chart or -1
  std::vector<char> used_;
  double best_cost_ = 0;
  int budget_ = 0;
};

}  // namespace reebdex
