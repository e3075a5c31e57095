#include "core/matching/model_distance.h"

#include <algorithm>
#include <cmath>

#include "core/matching/rigid_distance.h"
#include "core/matching/sample_distances.h"
#include "core/matching/spectral_distance.h"

namespace reebdex {
namespace {

// lambda = 0 everywhere, no area, no span, in the metric's scale. Constants, made once: the
// ranking bound prices unmatched charts for every model.
const ChartDescriptor& vanishing_chart(ChartMetric metric) {
  static const ChartDescriptor linear = chart_descriptor(0, 0, 0, Signature{}, SampleScale::linear);
  static const ChartDescriptor log = chart_descriptor(0, 0, 0, Signature{}, SampleScale::log);
  return sample_scale(metric) == SampleScale::log ? log : linear;
}

}  // namespace

SampleScale sample_scale(ChartMetric metric) {
  return metric == ChartMetric::signature_l1 ? SampleScale::linear : SampleScale::log;
}

double chart_distance(const ChartDescriptor& a, const ChartDescriptor& b, ChartMetric metric) {
  switch (metric) {
    case ChartMetric::signature_l1:  // the samples are in the metric's scale
    case ChartMetric::signature_log_l1:
      return mean_absolute_difference(a.samples, b.samples);
    case ChartMetric::attributes_l1:
      return std::abs(double(a.area_ratio) - b.area_ratio) +
             std::abs(double(a.f_span_ratio) - b.f_span_ratio);
  }
  return 0;
}

ModelDistanceOptions partial_options(ModelDistanceOptions options) {
  options.containment = true;
  options.subgraph = true;
  options.method = RankingMethod::rcu;
  options.unmatched = UnmatchedCost::constant;
  options.unmatched_price = kPartialUnmatchedPrice;
  return options;
}

double ModelMatcher::unmatched_cost(const ChartDescriptor& c) const {
  return unmatched_chart_cost(c, options_);
}

double unmatched_chart_cost(const ChartDescriptor& c, const ModelDistanceOptions& options) {
  double cost = 0;
  switch (options.unmatched) {
    case UnmatchedCost::free:
      return 0;
    case UnmatchedCost::constant:
      cost = options.unmatched_price;
      break;
    case UnmatchedCost::neutral:
      cost = chart_distance(c, vanishing_chart(options.metric), options.metric) +
             options.attribute_weight *
                 chart_distance(c, ChartDescriptor{}, ChartMetric::attributes_l1);
      break;
  }
  return options.area_weighted ? cost * c.area_ratio : cost;
}

double ModelMatcher::match_type(std::span<const ChartDescriptor> a,
                                std::span<const ChartDescriptor> b,
                                std::vector<ChartMatch>* matches) {
  const int rows = int(a.size()), cols = int(b.size());
  costs_.resize(std::size_t(rows) * cols);
  const bool samples = options_.metric != ChartMetric::attributes_l1;
  if (samples) sample_distances(a, b, costs_);  // the chart distances, vectorised
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      double d =
          samples ? costs_[std::size_t(i) * cols + j] : chart_distance(a[i], b[j], options_.metric);
      if (options_.attribute_weight > 0)
        d += options_.attribute_weight * chart_distance(a[i], b[j], ChartMetric::attributes_l1);
      if (options_.area_weighted)
        d *= options_.containment ? double(a[i].area_ratio)
                                  : 0.5 * (double(a[i].area_ratio) + b[j].area_ratio);
      costs_[std::size_t(i) * cols + j] = d;
    }
  double total = solver_.solve(costs_, rows, cols, &pairs_);
  used_a_.assign(rows, 0);
  used_b_.assign(cols, 0);
  for (const auto& [i, j] : pairs_) {
    used_a_[i] = used_b_[j] = 1;
    if (matches)
      matches->push_back({a[i].chart_id, b[j].chart_id, costs_[std::size_t(i) * cols + j]});
  }
  for (int i = 0; i < rows; ++i)
    if (!used_a_[i]) total += unmatched_cost(a[i]);
  if (!options_.containment)  // else the model's charts left over are free
    for (int j = 0; j < cols; ++j)
      if (!used_b_[j]) total += unmatched_cost(b[j]);
  return total;
}

double ModelMatcher::total(const ChartSet& query, const ChartSet& model,
                           std::vector<ChartMatch>* matches) {
  if (options_.part_matching()) return parts_.match(query, model, matches);
  double sum = match_type(query.annuli, model.annuli, matches);
  if (options_.split_disks_by_extremum) {
    const std::span<const ChartDescriptor> a(query.disks), b(model.disks);
    sum += match_type(a.first(query.minimum_disks), b.first(model.minimum_disks), matches) +
           match_type(a.subspan(query.minimum_disks), b.subspan(model.minimum_disks), matches);
  } else {
    sum += match_type(query.disks, model.disks, matches);
  }
  const double charts = double(std::max(query.size(), model.size()));
  return options_.normalise_by_charts && charts > 0 ? sum / charts : sum;
}

bool uses_charts(const ModelDistanceOptions& options) {
  return options.method == RankingMethod::rcu || options.method == RankingMethod::fused;
}

bool uses_spectrum(const ModelDistanceOptions& options) {
  return options.method == RankingMethod::spectral || options.method == RankingMethod::fused;
}

bool uses_rigid(const ModelDistanceOptions& options) {
  return options.method == RankingMethod::rigid ||
         (options.method == RankingMethod::fused && options.rigid_weight > 0);
}

double method_distance(const ModelDistanceOptions& options, double rcu, double spectral,
                       double rigid) {
  switch (options.method) {
    case RankingMethod::rcu:
      return rcu;
    case RankingMethod::spectral:
      return spectral;
    case RankingMethod::rigid:
      return rigid;
    case RankingMethod::fused:
      break;
  }
  return fused_distance(rcu, spectral, rigid, options.spectral_weight, options.rigid_weight);
}

double ModelMatcher::combined(double rcu, double spectral, double rigid) const {
  return method_distance(options_, rcu, spectral, rigid);
}

ShapeTerms shape_terms(const ChartSet& query, const ChartSet& model,
                       const ModelDistanceOptions& options) {
  ShapeTerms terms;
  if (uses_spectrum(options))
    terms.spectral =
        spectral_distance(query.log_spectrum, model.log_spectrum, options.spectral_form);
  if (uses_rigid(options)) terms.rigid = rigid_distance(query.rigid, model.rigid);
  return terms;
}

double ModelMatcher::distance(const ChartSet& query, const ChartSet& model) {
  return distance(query, model, shape_terms(query, model, options_));
}

double ModelMatcher::distance(const ChartSet& query, const ChartSet& model,
                              const ShapeTerms& terms) {
  const double rcu = uses_charts(options_) ? total(query, model, nullptr) : 0.0;
  return combined(rcu, terms.spectral, terms.rigid);
}

ModelDistance ModelMatcher::distance_with_matches(const ChartSet& query, const ChartSet& model) {
  ModelDistance out;
  out.rcu = total(query, model, &out.matches);
  out.spectral = spectral_distance(query.log_spectrum, model.log_spectrum, options_.spectral_form);
  out.rigid = rigid_distance(query.rigid, model.rigid);
  out.distance = combined(out.rcu, out.spectral, out.rigid);
  return out;
}

ModelDistance model_distance(const ChartSet& query, const ChartSet& model,
                             const ModelDistanceOptions& options) {
  return ModelMatcher(options).distance_with_matches(query, model);
}

}  // namespace reebdex
