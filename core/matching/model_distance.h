// The distance between two shapes (docs/matching.md, Model distance): an optimal one-to-one
// assignment between their charts, disks with disks and annuli with annuli, minimising the sum of
// chart distances; charts left over (the larger set's surplus) cost a price of their own.
#pragma once

#include <span>
#include <vector>

#include "core/matching/assignment.h"
#include "core/matching/chart_set.h"

namespace reebdex {

enum class ChartMetric {
  signature_l1,      // the paper: mean |lambda_a - lambda_b| over the 64 samples
  signature_log_l1,  // mean |log lambda_a - log lambda_b|: every ratio counts equally
  attributes_l1,     // the paper's HBA row: |area ratio| + |f-span ratio| differences only
};

// The scale a metric compares samples in: the ChartSets it ranks must be built in it.
SampleScale sample_scale(ChartMetric metric);

// What a model distance is made of (docs/matching.md, Spectral term).
enum class RankingMethod {
  rcu,       // the charts' optimal matching alone (the paper)
  spectral,  // the Laplace-Beltrami spectra alone (ShapeDNA)
  fused,     // fused_distance of the two
};

enum class UnmatchedCost {
  free,      // left-over charts cost nothing
  constant,  // each left-over chart costs unmatched_price
  neutral,   // each costs its distance to a vanishing chart (lambda = 0, attributes 0)
};

struct ModelDistanceOptions {
  ChartMetric metric = ChartMetric::signature_log_l1;
  UnmatchedCost unmatched = UnmatchedCost::constant;
  double unmatched_price = 1.0;
  bool area_weighted = true;  // scale each chart's cost by its (mean) area ratio
  // Adds this many times the attributes' distance (area and f-span ratios, the HBA descriptor)
  // to the signature distance of two charts.
  double attribute_weight = 0;
  // Divide the total by the larger chart count. Off by default: with area weighting the total
  // is already a share of the surface, and dividing again penalises finely cut shapes twice.
  bool normalise_by_charts = false;
  // Match disks around minima of f (the feature points' tips) only with each other, and disks
  // around maxima (where geodesic fronts meet) only with each other.
  bool split_disks_by_extremum = false;
  // When both shapes have a spectrum; a shape without one is ranked by its charts alone (fused),
  // or last (spectral).
  RankingMethod method = RankingMethod::fused;
  double spectral_weight = 0.95;  // w of fused_distance, chosen on the development sets
  // Partial similarity (docs/matching.md): how well the model contains the query. A pair costs
  // its distance weighted by the query chart's area alone, the query's left-over charts their
  // share of the query, the model's left-over charts nothing (the rest of the model is free).
  bool containment = false;
};

// The options of a partial search made from a collection's: containment, and the charts alone
// (a part's spectrum is not its whole's).
ModelDistanceOptions partial_options(ModelDistanceOptions options);

struct ChartMatch {
  int query_chart = 0, model_chart = 0;  // ids in each shape's chart list
  double distance = 0;
};

struct ModelDistance {
  double distance = 0;  // as the method ranks
  double rcu = 0;       // the parts: the charts' matching and the spectra's distance
  double spectral = 0;
  std::vector<ChartMatch> matches;
};

// Chart distance under `metric` (0 for identical charts).
double chart_distance(const ChartDescriptor& a, const ChartDescriptor& b, ChartMetric metric);
// What a chart left over costs under `options` (its share of the surface when area-weighted).
double unmatched_chart_cost(const ChartDescriptor& c, const ModelDistanceOptions& options);

// Reusable matcher: keeps its cost matrices and solver between calls (one per thread).
class ModelMatcher {
 public:
  explicit ModelMatcher(ModelDistanceOptions options = {}) : options_(options) {}

  // As the method ranks; only the parts the method needs are computed.
  double distance(const ChartSet& query, const ChartSet& model);
  // With both parts and the chart matches, whatever the method.
  ModelDistance distance_with_matches(const ChartSet& query, const ChartSet& model);

  const ModelDistanceOptions& options() const { return options_; }

 private:
  double total(const ChartSet& query, const ChartSet& model, std::vector<ChartMatch>* matches);
  double combined(double rcu, double spectral) const;
  double match_type(std::span<const ChartDescriptor> a, std::span<const ChartDescriptor> b,
                    std::vector<ChartMatch>* matches);
  double unmatched_cost(const ChartDescriptor& c) const;

  ModelDistanceOptions options_;
  AssignmentSolver solver_;
  std::vector<double> costs_;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<char> used_a_, used_b_;
};

// One-off distance between two shapes.
ModelDistance model_distance(const ChartSet& query, const ChartSet& model,
                             const ModelDistanceOptions& options = {});

}  // namespace reebdex
