#include "core/matching/summary_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/signatures/panoramic_views.h"

namespace reebdex {
namespace {

using Term = SummaryQuery::Term;

// The term weights of method_distance's fusion, as logarithms of the terms add up.
void set_weights(SummaryQuery& q, const ChartSet& query, const ModelDistanceOptions& o) {
  const bool spectrum = !query.log_spectrum.empty();
  const bool rigid = query.rigid.size() == panorama_size();
  switch (o.method) {
    case RankingMethod::rcu:
      q.charts_weight = 1;
      return;
    case RankingMethod::spectral:
      if (spectrum) q.spectral_weight = 1;
      return;
    case RankingMethod::rigid:
      if (rigid) q.rigid_weight = 1;
      return;
    case RankingMethod::fused:
      break;
  }
  // fused_distance: a term either side lacks is left out; a model lacking one is bounded later.
  const double w = o.spectral_weight, r = o.rigid_weight;
  double charts = 1, spectral = 0;
  if (!spectrum) {
    q.spectrum = Term::none;
  } else if (w >= 1) {
    charts = 0, spectral = 1;
  } else if (w > 0) {
    charts = 1 - w, spectral = w;
  }
  double rigid_share = 0;
  if (uses_rigid(o) && !rigid) {
    q.rigid = Term::none;
  } else if (uses_rigid(o)) {
    rigid_share = std::min(r, 1.0);
  }
  q.charts_weight = float(charts * (1 - rigid_share));
  q.spectral_weight = float(spectral * (1 - rigid_share));
  q.rigid_weight = float(rigid_share);
}

void set_spectrum(SummaryQuery& q, const ChartSet& query, const ModelDistanceOptions& o) {
  q.eigenvalues = int(std::min<std::size_t>(query.log_spectrum.size(), kSummaryEigenvalues));
  // Clamped as the models' stored values are: a difference of clamped values is never longer.
  for (int e = 0; e < q.eigenvalues; ++e)
    q.log_spectrum[e] = summary_clamp(query.log_spectrum[std::size_t(e)]);
  q.spectral_l1 = o.spectral_form == SpectralForm::log_l1;
  // The Weyl form compares eigenvalues, not their logarithms: no bound but 0 from the summary.
  if (o.spectral_form == SpectralForm::weyl_l2) q.spectral_weight = q.spectral_weight > 0 ? -1 : 0;
}

void set_rigid(SummaryQuery& q, const ChartSet& query) {
  if (panorama_part_sums(query.rigid, q.rigid_parts))
    for (float& part : q.rigid_parts) part = summary_clamp(part);
}

void set_charts(SummaryQuery& q, const ChartSet& query, const ModelDistanceOptions& o) {
  const std::span<const ChartDescriptor> groups[2] = {query.annuli, query.disks};
  for (int g = 0; g < 2; ++g)
    for (const ChartDescriptor& c : groups[g]) {
      const float mean = summary_clamp(mean_sample(c));
      // The means are sums of 64 floats: rounding moves them by far less than this.
      q.groups[g].push_back(
          {mean, c.area_ratio, float(unmatched_chart_cost(c, o)), 1e-5f * (1 + std::abs(mean))});
    }
  q.area_weighted = o.area_weighted;
  q.containment = o.containment;
  q.chart_means = o.metric != ChartMetric::attributes_l1;
  q.surplus_price = o.unmatched == UnmatchedCost::constant && !o.containment
                        ? float(o.unmatched_price)
                        : 0.0f;  // free, or neutral's distance to nothing: at least 0
  q.normalise = o.normalise_by_charts;
  q.query_charts = float(query.size());
}

constexpr float kTiny = 1e-30f;
constexpr float kMinusInfinity = -std::numeric_limits<float>::infinity();

}  // namespace

SummaryQuery summary_query(const ChartSet& query, const ModelDistanceOptions& options) {
  SummaryQuery q;
  if (options.part_matching()) return q;  // every weight 0: nothing bounded
  // Views of another size: the distance compares them with a model's of that size, whose summary
  // has none (rigid_distance); nothing is bounded.
  if (uses_rigid(options) && !query.rigid.empty() && query.rigid.size() != panorama_size())
    return q;
  set_weights(q, query, options);
  if (q.spectral_weight != 0 && q.spectrum != Term::none) q.spectrum = Term::bounded;
  if (q.rigid_weight > 0) q.rigid = Term::bounded;
  q.charts = q.charts_weight > 0;
  set_spectrum(q, query, options);
  set_rigid(q, query);
  set_charts(q, query, options);
  return q;
}

SummaryQuery with_pivots(SummaryQuery q, const ChartSet& query, const RigidPivots* pivots) {
  q.pivots = pivots;
  q.pivot_count = 0;
  if (pivots && q.rigid == Term::bounded && pivots->distances(query.rigid, q.pivot_distances))
    q.pivot_count = pivots->size();
  // Clamped as the models' stored distances are: unclamped, a query past kSummaryFar from a pivot
  // would bound every model also past it by the query's excess over kSummaryFar.
  for (int p = 0; p < q.pivot_count; ++p)
    q.pivot_distances[p] = summary_clamp(q.pivot_distances[p]);
  return q;
}

namespace {

float pivot_bound(float query, float model) {
  // Both distances are float sums of 486 terms (relative error under 1e-5), the model's also a
  // half float's rounding.
  return std::abs(query - model) - summary_error(model) - 1e-4f * (query + model);
}

}  // namespace

void summary_log_bounds_plain(const SummaryQuery& q, const SummaryColumns& columns,
                              std::span<float> out) {
  using namespace summary_column;
  const bool any = q.charts || q.spectrum == Term::bounded || q.rigid == Term::bounded;
  const int pivots = shared_pivot_count(q, columns);
  for (std::size_t row = 0; row < columns.size(); ++row) {
    const auto at = [&](int c) { return columns.value(row, c); };
    // A stored value's distance to x, less its rounding; a stored area, less its rounding.
    const auto apart = [&](float x, int c) {
      const float m = at(c);
      return std::max(0.0f, std::abs(x - m) - summary_error(m));
    };
    const auto area_at = [&](int c) { return std::max(0.0f, at(c) - summary_error(at(c))); };
    // A stored chart count's range of whole numbers (past 2048 a half float skips some).
    const auto count_at_least = [&](int c) { return std::ceil(at(c) - summary_error(at(c))); };
    const auto count_at_most = [&](int c) { return std::floor(at(c) + summary_error(at(c))); };
    float log_bound = 0;
    bool nothing = !any || q.spectral_weight < 0;
    if (q.spectrum == Term::bounded) {
      const float count = at(eigenvalue_count);
      float sum = 0;
      for (int e = 0; e < q.eigenvalues; ++e) {
        const float d = apart(q.log_spectrum[e], eigenvalues + e);
        if (float(e) < count) sum += q.spectral_l1 ? std::abs(d) : d * d;
      }
      const float s = (q.spectral_l1 ? sum : std::sqrt(sum)) * (1 - 1e-5f);
      nothing |= count == 0 || !(s > kTiny);
      log_bound += q.spectral_weight * std::log(std::max(s, kTiny));
    }
    if (q.rigid == Term::bounded) {
      float pair[3][3];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          float sum = 0;
          for (int t = 0; t < kCylinderParts; ++t)
            sum += apart(q.rigid_parts[kCylinderParts * a + t], rigid + kCylinderParts * b + t);
          pair[a][b] = sum;
        }
      float best =
          std::min({pair[0][0] + pair[1][1] + pair[2][2], pair[0][0] + pair[1][2] + pair[2][1],
                    pair[0][1] + pair[1][0] + pair[2][2], pair[0][1] + pair[1][2] + pair[2][0],
                    pair[0][2] + pair[1][0] + pair[2][1], pair[0][2] + pair[1][1] + pair[2][0]});
      for (int p = 0; p < pivots; ++p)
        best = std::max(best, pivot_bound(q.pivot_distances[p], columns.pivot_value(row, p)));
      const float r = best * (1 - 1e-4f) - 2e-5f;
      nothing |= std::isnan(at(rigid)) || !(r > kTiny);
      log_bound += q.rigid_weight * std::log(std::max(r, kTiny));
    }
    if (q.charts) {
      float sum = 0;
      for (int g = 0; g < 2; ++g) {
        const int first = chart_group(g);
        const float smallest = area_at(first + smallest_area),
                    count = count_at_least(first + chart_count);
        for (const SummaryQuery::Chart& c : q.groups[g]) {
          float pair = 0;
          if (q.chart_means) {
            // A pair costs at least its area weight times the gap of the means, shrunk for
            // rounding; the query chart pairs with a slot or with one of the rest.
            const auto cost = [&](float gap, float area) {
              const float weight = !q.area_weighted ? 1.0f
                                   : q.containment  ? c.area
                                                    : 0.5f * (c.area + area);
              return weight * std::max(0.0f, gap * (1 - 1e-4f) - c.margin);
            };
            const float lowest = at(first + rest_lowest_mean),
                        highest = at(first + rest_highest_mean);
            pair = cost(std::max({lowest - summary_error(lowest) - c.mean,
                                  c.mean - highest - summary_error(highest), 0.0f}),
                        area_at(first + rest_smallest_area));
            for (int s = 0; s < kSummarySlots; ++s)
              pair = std::min(
                  pair, cost(apart(c.mean, first + slot_mean + s), area_at(first + slot_area + s)));
          }
          sum += std::min(pair, c.unmatched);
        }
        const float surplus = std::max(0.0f, count - float(q.groups[g].size()));
        sum += surplus * q.surplus_price * (q.area_weighted ? smallest : 1.0f);
      }
      if (q.normalise) {
        const float charts =
            std::max(q.query_charts, count_at_most(chart_group(0) + chart_count) +
                                         count_at_most(chart_group(1) + chart_count));
        if (charts > 0) sum /= charts;
      }
      const float rcu = sum * (1 - 1e-4f);
      nothing |= !(rcu > kTiny);
      log_bound += q.charts_weight * std::log(std::max(rcu, kTiny));
    }
    out[row] = nothing ? kMinusInfinity : log_bound - 1e-5f - 1e-6f * std::abs(log_bound);
  }
}

}  // namespace reebdex
