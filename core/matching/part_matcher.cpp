#include "core/matching/part_matcher.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "core/matching/model_distance.h"
#include "core/matching/piece_distance.h"

namespace reebdex {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

struct GroupedCharts {
  std::vector<const ChartDescriptor*> charts;
  std::vector<ChartGroup> groups;
};

// The set's charts with their groups; `leave_out_cut`: without those over a cut's cap (not the
// shape's surface; a tip's disk reaching the cut is not over_cut, but a piece compared as one).
GroupedCharts grouped(const ChartSet& set, bool leave_out_cut) {
  GroupedCharts out;
  for (std::size_t i = 0; i < set.disks.size(); ++i) {
    if (leave_out_cut && set.disks[i].over_cut) continue;
    out.charts.push_back(&set.disks[i]);
    out.groups.push_back(i < set.minimum_disks ? ChartGroup::minimum_disk
                                               : ChartGroup::maximum_disk);
  }
  for (const ChartDescriptor& c : set.annuli) {
    if (leave_out_cut && c.over_cut) continue;
    out.charts.push_back(&c);
    out.groups.push_back(ChartGroup::annulus);
  }
  return out;
}

double area_of(const GroupedCharts& g) {
  double sum = 0;
  for (const ChartDescriptor* c : g.charts) sum += c->area_ratio;
  return sum;
}

bool has_nodes(const ChartSet& set) {
  for (const ChartDescriptor& c : set.disks)
    if (c.lower_node >= 0) return true;
  for (const ChartDescriptor& c : set.annuli)
    if (c.lower_node >= 0) return true;
  return false;
}

}  // namespace

std::optional<Error> part_query_error(const ChartSet& query) {
  if (query.size() <= kMaxPartCharts) return std::nullopt;
  return Error{"part_too_complex", "the part has " + std::to_string(query.size()) +
                                       " Reeb charts; a partial search "
                                       "takes at most " +
                                       std::to_string(kMaxPartCharts)};
}

// Breadth first over touching query charts from the largest, so that each chart after the
// first of its component is constrained by one already placed.
void PartMatcher::prepare_query(const ChartSet& query) {
  const QueryKey key{&query, query.disks.data(), query.annuli.data(), query.disks.size(),
                     query.annuli.size()};
  if (key == prepared_) return;
  prepared_ = key;
  GroupedCharts charts = grouped(query, true);
  if (area_of(charts) < kLeastShareAwayFromCut * area_of(grouped(query, false)))
    charts = grouped(query, false);
  query_has_nodes_ = has_nodes(query);
  const std::size_t n = charts.charts.size();
  std::vector<int> by_area(n);
  std::iota(by_area.begin(), by_area.end(), 0);
  std::stable_sort(by_area.begin(), by_area.end(), [&](int a, int b) {
    return charts.charts[a]->area_ratio > charts.charts[b]->area_ratio;
  });
  std::vector<char> placed(n, 0);
  std::vector<int> order;
  for (int start : by_area) {
    if (placed[start]) continue;
    placed[start] = 1;
    order.push_back(start);
    for (std::size_t head = order.size() - 1; head < order.size(); ++head)
      for (std::size_t other = 0; other < n; ++other)
        if (!placed[other] && charts_touch(*charts.charts[order[head]], *charts.charts[other])) {
          placed[other] = 1;
          order.push_back(int(other));
        }
  }
  query_.clear();
  query_group_.clear();
  for (int q : order) {
    query_.push_back(charts.charts[q]);
    query_group_.push_back(charts.groups[q]);
  }
  earlier_neighbours_.assign(n, {});
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t e = 0; e < p; ++e)
      if (charts_touch(*query_[p], *query_[e])) earlier_neighbours_[p].push_back(int(e));
}

void PartMatcher::collect_model(const ChartSet& model) {
  GroupedCharts charts = grouped(model, false);
  model_.swap(charts.charts);
  model_group_.swap(charts.groups);
  use_adjacency_ = query_has_nodes_ && has_nodes(model);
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
    const ChartGroup qg = query_group_[i];
    // A pair is a candidate only below the chart's price: pieces need not be priced above it.
    const double area = options_.area_weighted ? double(q.area_ratio) : 1.0;
    const double limit = options_.attribute_weight > 0 || area <= 0 ? kNever : price_[i] / area;
    for (std::size_t j = 0; j < m; ++j) {
      const ChartGroup mg = model_group_[j];
      if ((qg == ChartGroup::annulus) != (mg == ChartGroup::annulus)) continue;
      if (qg == ChartGroup::minimum_disk && mg != ChartGroup::minimum_disk) continue;
      const ChartDescriptor& c = *model_[j];
      double d = qg == ChartGroup::minimum_disk && pieces ? piece_distance(q, c, limit)
                                                          : chart_distance(q, c, options_.metric);
      if (options_.attribute_weight > 0)
        d += options_.attribute_weight * chart_distance(q, c, ChartMetric::attributes_l1);
      d *= area;
      if (d < price_[i]) cost_[i * m + j] = d;
    }
  }
}

void PartMatcher::place_candidates() {
  const std::size_t n = query_.size(), m = model_.size();
  // Resized, not assigned: the inner vectors keep their storage from call to call.
  candidates_.resize(std::max(candidates_.size(), n));
  rest_bound_.assign(n + 1, 0);
  for (std::size_t p = 0; p < n; ++p) {
    std::vector<int>& c = candidates_[p];
    c.clear();
    for (std::size_t j = 0; j < m; ++j)
      if (cost_[p * m + j] < kNever) c.push_back(int(j));
    std::stable_sort(c.begin(), c.end(),
                     [&](int a, int b) { return cost_[p * m + a] < cost_[p * m + b]; });
  }
  for (std::size_t p = n; p-- > 0;) {
    const double cheapest = candidates_[p].empty()
                                ? price_[p]
                                : std::min(price_[p], cost_[p * m + candidates_[p].front()]);
    rest_bound_[p] = rest_bound_[p + 1] + cheapest;
  }
}

// Model chart j may take the chart at `position` if it touches the model charts of every
// earlier, matched query chart that touches this one.
bool PartMatcher::allowed(std::size_t position, int model_chart) const {
  if (!use_adjacency_) return true;
  for (int e : earlier_neighbours_[position]) {
    const int other = current_[e];
    if (other >= 0 && !charts_touch(*model_[model_chart], *model_[other])) return false;
  }
  return true;
}

void PartMatcher::search(std::size_t position, double cost) {
  if (cost + rest_bound_[position] >= best_cost_) return;
  if (position == query_.size()) {
    best_cost_ = cost;
    best_ = current_;
    return;
  }
  if (--budget_ < 0 && !best_.empty()) return;
  const std::size_t m = model_.size();
  for (int j : candidates_[position]) {
    if (used_[j] || !allowed(position, j)) continue;
    used_[j] = 1;
    current_[position] = j;
    search(position + 1, cost + cost_[position * m + j]);
    used_[j] = 0;
    current_[position] = -1;
  }
  search(position + 1, cost + price_[position]);  // left over
}

double PartMatcher::match(const ChartSet& query, const ChartSet& model,
                          std::vector<ChartMatch>* matches) {
  prepare_query(query);
  collect_model(model);
  price_pairs();
  place_candidates();
  const std::size_t n = query_.size(), m = model_.size();
  current_.assign(n, -1);
  used_.assign(m, 0);
  best_.clear();
  best_cost_ = kNever;
  budget_ = kPartSearchBudget;
  search(0, 0);
  if (matches)
    for (std::size_t p = 0; p < n; ++p)
      if (best_[p] >= 0)
        matches->push_back(
            {query_[p]->chart_id, model_[best_[p]]->chart_id, cost_[p * m + best_[p]]});
  return best_cost_;
}

}  // namespace reebdex
