// The distance between two shapes (docs/matching.md, Model distance): an optimal one-to-one
// assignment between their charts, disks with disks and annuli with annuli, minimising the sum of
// chart distances; charts left over (the larger set's surplus) cost a price of their own.
#pragma once

#include <span>
#include <vector>

#include "core/matching/assignment.h"
#include "core/matching/chart_set.h"
#include "core/matching/distance_options.h"
#include "core/matching/part_matcher.h"

namespace reebdex {

struct ModelDistance {
  double distance = 0;  // as the method ranks
  double rcu = 0;       // the parts: the charts' matching, the spectra's distance and the
  double spectral = 0;  // panoramic views' (kNoSpectralDistance, kNoRigidDistance: none)
  double rigid = 0;
  std::vector<ChartMatch> matches;
};

// Whether the method reads the charts, the spectra, the panoramic views.
bool uses_charts(const ModelDistanceOptions& options);
bool uses_spectrum(const ModelDistanceOptions& options);
bool uses_rigid(const ModelDistanceOptions& options);
// The distance the method ranks by, from the parts it reads. A term one side lacks: `fused`
// leaves it out, a method of that term alone ranks the model last (its kNo... value).
double method_distance(const ModelDistanceOptions& options, double rcu, double spectral,
                       double rigid);

// The parts of a distance that are not the charts': the spectra's and the panoramic views'
// distances where the method reads them (0 where it does not). They are exact in a bound as in
// the distance, so a ranking computes them once a model and gives them to both.
struct ShapeTerms {
  double spectral = 0, rigid = 0;
};
ShapeTerms shape_terms(const ChartSet& query, const ChartSet& model,
                       const ModelDistanceOptions& options);

// Chart distance under `metric` (0 for identical charts).
double chart_distance(const ChartDescriptor& a, const ChartDescriptor& b, ChartMetric metric);
// What a chart left over costs under `options` (its share of the surface when area-weighted).
double unmatched_chart_cost(const ChartDescriptor& c, const ModelDistanceOptions& options);

// Reusable matcher: keeps its cost matrices and solver between calls (one per thread).
class ModelMatcher {
 public:
  explicit ModelMatcher(ModelDistanceOptions options = {}) : options_(options), parts_(options) {}

  // As the method ranks; only the parts the method needs are computed.
  double distance(const ChartSet& query, const ChartSet& model);
  // The same given the pair's shape_terms: only the charts are matched.
  double distance(const ChartSet& query, const ChartSet& model, const ShapeTerms& terms);
  // With both parts and the chart matches, whatever the method.
  ModelDistance distance_with_matches(const ChartSet& query, const ChartSet& model);

  const ModelDistanceOptions& options() const { return options_; }

 private:
  double total(const ChartSet& query, const ChartSet& model, std::vector<ChartMatch>* matches);
  double combined(double rcu, double spectral, double rigid) const;
  double match_type(std::span<const ChartDescriptor> a, std::span<const ChartDescriptor> b,
                    std::vector<ChartMatch>* matches);
  double unmatched_cost(const ChartDescriptor& c) const;

  ModelDistanceOptions options_;
  AssignmentSolver solver_;
  PartMatcher parts_;
  std::vector<double> costs_;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<char> used_a_, used_b_;
};

// One-off distance between two shapes.
ModelDistance model_distance(const ChartSet& query, const ChartSet& model,
                             const ModelDistanceOptions& options = {});

}  // namespace reebdex
