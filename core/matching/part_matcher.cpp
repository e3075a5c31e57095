#include "core/matching/part_matcher.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "core/matching/model_distance.h"
#include "core/matching/piece_distance.h"

namespace reebdex {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// A chart over a cut's cap is not the shape's surface: left out of the query (a tip's disk
// reaching the cut is not over_cut, but a piece compared as one).
void add_group(const ChartSet& set, std::vector<const ChartDescriptor*>& charts,
               std::vector<ChartGroup>& groups) {
  for (std::size_t i = 0; i < set.disks.size(); ++i) {
    const bool minimum = i < set.minimum_disks;
    if (set.disks[i].over_cut) continue;
    charts.push_back(&set.disks[i]);
    groups.push_back(minimum ? ChartGroup::minimum_disk : ChartGroup::maximum_disk);
  }
  for (const ChartDescriptor& c : set.annuli) {
    if (c.over_cut) continue;
    charts.push_back(&c);
    groups.push_back(ChartGroup::annulus);
  }
}

bool has_nodes(const ChartSet& set) {
  for (const ChartDescriptor& c : set.disks)
    if (c.lower_node >= 0) return true;
  for (const ChartDescriptor& c : set.annuli)
    if (c.lower_node >= 0) return true;
  return false;
}

}  // namespace

void PartMatcher::collect(const ChartSet& query, const ChartSet& model) {
  query_.clear();
  model_.clear();
  query_group_.clear();
  model_group_.clear();
  add_group(query, query_, query_group_);
  add_group(model, model_, model_group_);
  adjacency_ = has_nodes(query) && has_nodes(model);
  const std::size_t m = model_.size();
  touch_.assign(m * m, 0);
  if (adjacency_)
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b)
        touch_[a * m + b] = touch_[b * m + a] = charts_touch(*model_[a], *model_[b]);
}

// A query tip's disk against the model's tip disks as a piece of one; other disks against any
// disk, annuli against annuli, whole. A pair no cheaper than leaving the chart over is never
// worth making (leaving it over constrains nothing), so it is not a candidate.
void PartMatcher::price_pairs() {
  const std::size_t n = query_.size(), m = model_.size();
  cost_.assign(n * m, kNever);
  price_.resize(n);
  const bool pieces = options_.metric != ChartMetric::attributes_l1;
  for (std::size_t i = 0; i < n; ++i) {
    const ChartDescriptor& q = *query_[i];
    price_[i] = unmatched_chart_cost(q, options_);
    for (std::size_t j = 0; j < m; ++j) {
      const ChartGroup qg = query_group_[i], mg = model_group_[j];
      const bool annulus = qg == ChartGroup::annulus;
      if (annulus != (mg == ChartGroup::annulus)) continue;
      if (qg == ChartGroup::minimum_disk && mg != ChartGroup::minimum_disk) continue;
      const ChartDescriptor& c = *model_[j];
      // A pair is a candidate only below the chart's price: pieces need not be priced above it.
      const double area = options_.area_weighted ? double(q.area_ratio) : 1.0;
      const double limit = options_.attribute_weight > 0 || area <= 0
                               ? std::numeric_limits<double>::infinity()
                               : price_[i] / area;
      double d = qg == ChartGroup::minimum_disk && pieces ? piece_distance(q, c, limit)
                                                          : chart_distance(q, c, options_.metric);
      if (options_.attribute_weight > 0)
        d += options_.attribute_weight * chart_distance(q, c, ChartMetric::attributes_l1);
      d *= area;
      if (d < price_[i]) cost_[i * m + j] = d;
    }
  }
}

// Breadth first over touching query charts from the largest, so that each chart after the
// first of its component is constrained by one already placed.
void PartMatcher::order_query() {
  const std::size_t n = query_.size(), m = model_.size();
  by_area_.resize(n);
  std::iota(by_area_.begin(), by_area_.end(), 0);
  std::stable_sort(by_area_.begin(), by_area_.end(),
                   [&](int a, int b) { return query_[a]->area_ratio > query_[b]->area_ratio; });
  placed_.assign(n, 0);
  order_.clear();
  for (int start : by_area_) {
    if (placed_[start]) continue;
    placed_[start] = 1;
    order_.push_back(start);
    for (std::size_t head = order_.size() - 1; head < order_.size(); ++head)
      for (std::size_t other = 0; other < n; ++other)
        if (!placed_[other] && adjacency_ && charts_touch(*query_[order_[head]], *query_[other])) {
          placed_[other] = 1;
          order_.push_back(int(other));
        }
  }
  // Resized, not assigned: the inner vectors keep their storage from call to call.
  candidates_.resize(std::max(candidates_.size(), n));
  earlier_neighbours_.resize(std::max(earlier_neighbours_.size(), n));
  for (std::size_t p = 0; p < n; ++p) {
    candidates_[p].clear();
    earlier_neighbours_[p].clear();
  }
  rest_bound_.assign(n + 1, 0);
  for (std::size_t p = 0; p < n; ++p) {
    const int q = order_[p];
    for (std::size_t j = 0; j < m; ++j)
      if (cost_[q * m + j] < kNever) candidates_[p].push_back(int(j));
    std::stable_sort(candidates_[p].begin(), candidates_[p].end(),
                     [&](int a, int b) { return cost_[q * m + a] < cost_[q * m + b]; });
    if (adjacency_)
      for (std::size_t e = 0; e < p; ++e)
        if (charts_touch(*query_[q], *query_[order_[e]])) earlier_neighbours_[p].push_back(int(e));
  }
  for (std::size_t p = n; p-- > 0;) {
    const int q = order_[p];
    const double cheapest = candidates_[p].empty()
                                ? price_[q]
                                : std::min(price_[q], cost_[q * m + candidates_[p].front()]);
    rest_bound_[p] = rest_bound_[p + 1] + cheapest;
  }
}

// Model chart j may take the chart at `position` if it touches the model charts of every
// earlier, matched query chart that touches this one.
bool PartMatcher::allowed(std::size_t position, int model_chart) const {
  const std::size_t m = model_.size();
  for (int e : earlier_neighbours_[position]) {
    const int other = current_[e];
    if (other >= 0 && !touch_[std::size_t(model_chart) * m + other]) return false;
  }
  return true;
}

void PartMatcher::search(std::size_t position, double cost) {
  if (cost + rest_bound_[position] >= best_cost_) return;
  if (position == order_.size()) {
    best_cost_ = cost;
    best_ = current_;
    return;
  }
  if (--budget_ < 0 && !best_.empty()) return;
  const int q = order_[position];
  const std::size_t m = model_.size();
  for (int j : candidates_[position]) {
    if (used_[j] || !allowed(position, j)) continue;
    used_[j] = 1;
    current_[position] = j;
    search(position + 1, cost + cost_[q * m + j]);
    used_[j] = 0;
    current_[position] = -1;
  }
  search(position + 1, cost + price_[q]);  // left over
}

double PartMatcher::match(const ChartSet& query, const ChartSet& model,
                          std::vector<ChartMatch>* matches) {
  collect(query, model);
  price_pairs();
  order_query();
  const std::size_t n = query_.size(), m = model_.size();
  current_.assign(n, -1);
  used_.assign(m, 0);
  best_.clear();
  best_cost_ = kNever;
  budget_ = kPartSearchBudget;
  search(0, 0);
  if (matches)
    for (std::size_t p = 0; p < n; ++p)
      if (best_[p] >= 0) {
        const int q = order_[p], j = best_[p];
        matches->push_back({query_[q]->chart_id, model_[j]->chart_id, cost_[q * m + j]});
      }
  return best_cost_;
}

}  // namespace reebdex
