// What a model distance is made of and how it is computed (docs/matching.md): the options every
// matcher, bound and ranking share, and the chart pairs a match reports.
#pragma once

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
  rigid,     // the panoramic views alone (core/signatures/panoramic_views.h): extrinsic
  fused,     // fused_distance of the three
};

// How two log spectra (core/matching/spectral_distance.h) are compared.
enum class SpectralForm {
  log_l2,   // sqrt(sum (log a_i - log b_i)^2): a ratio counts the same at every rank
  log_l1,   // sum |log a_i - log b_i|
  weyl_l2,  // sqrt(sum ((a_i - b_i) / i)^2): ShapeDNA with Reuter's normalisation lambda_i / i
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
  // The rigid term's share of fused_distance: fixed by a collection's `rigid_weight` setting, or
  // chosen from the collection's term agreement (core/matching/term_agreement.h) under `auto`.
  double rigid_weight = 0;
  SpectralForm spectral_form = SpectralForm::log_l2;
  // Partial similarity (docs/matching.md): how well the model contains the query. A pair costs
  // its distance weighted by the query chart's area alone, the query's left-over charts their
  // unmatched cost (the price times their share of the query), the model's left-over charts
  // nothing (the rest of the model is free).
  bool containment = false;
  // With containment: the sub-graph matching of core/matching/part_matcher.h (matched model
  // charts touching as the query's do, tips compared as pieces, charts over a cut left out; it
  // never normalises by chart counts). Off: the plain assignment, every chart in it.
  bool subgraph = true;

  // Whether a distance is the sub-graph matching's (core/matching/part_matcher.h).
  bool part_matching() const { return containment && subgraph; }
};

// The options of a partial search made from a collection's: containment, and the charts alone
// (a part's spectrum is not its whole's).
ModelDistanceOptions partial_options(ModelDistanceOptions options);
// What a query chart left over costs in partial mode (times its area share), whatever the
// collection's price: low, so that a chart of the part that is nowhere in a model (a piece the
// cut changed) costs little rather than forcing a poor match. Chosen on the TOSCA parts (README,
// Parts): NN 19.9 % at 1 (the global price), 33.3 % at 0.3, 41.8 % at 0.1, 46.8 % at 0.05, 42.1 %
// at 0.03, 25.9 % at 0.015.
constexpr double kPartialUnmatchedPrice = 0.05;

struct ChartMatch {
  int query_chart = 0, model_chart = 0;  // ids in each shape's chart list
  double distance = 0;
};

}  // namespace reebdex
