// Chart sets for the tests of ranking and its bounds: random ones, TOSCA's real ones with
// perturbed copies, and every option that shapes a distance.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/matching/chart_set.h"
#include "core/matching/model_distance.h"
#include "core/pipeline/analysis_chart_set.h"
#include "core/pipeline/mesh_analysis.h"
#include "core/signatures/panoramic_views.h"

namespace reebdex {

inline ChartDescriptor random_chart(std::mt19937& rng, int id, SampleScale scale) {
  std::uniform_real_distribution<float> lambda(0.001f, 3.0f);
  const float area = lambda(rng) / 30, span = lambda(rng) / 3;
  Signature samples;
  for (float& x : samples) x = lambda(rng);
  return chart_descriptor(id, area, span, samples, scale);
}

inline ChartSet random_set(std::mt19937& rng, bool spectrum, SampleScale scale = SampleScale::log) {
  std::uniform_int_distribution<int> count(0, 9);
  ChartSet s;
  int id = 0;
  for (int i = count(rng); i > 0; --i) s.disks.push_back(random_chart(rng, id++, scale));
  s.minimum_disks = s.disks.size() / 2;
  for (int i = count(rng) / 2; i > 0; --i) s.annuli.push_back(random_chart(rng, id++, scale));
  std::uniform_real_distribution<float> log_eigen(0, 6);
  if (spectrum)
    for (int k = 0; k < 20; ++k) s.log_spectrum.push_back(log_eigen(rng));
  std::uniform_real_distribution<float> coefficient(0, 1);
  if (spectrum)  // the panoramic views, of their real size
    for (std::size_t k = 0; k < panorama_size(); ++k) s.rigid.push_back(coefficient(rng));
  return s;
}

// `count` random sets drawn twice from the same seed, in linear and in log scale (one in 7
// without a spectrum or views): each metric ranks the sets of its own scale.
inline std::pair<std::vector<ChartSet>, std::vector<ChartSet>> random_sets_in_both_scales(
    int count) {
  std::mt19937 linear_rng(15), log_rng(15);
  std::vector<ChartSet> linear_sets, log_sets;
  for (int i = 0; i < count; ++i) {
    linear_sets.push_back(random_set(linear_rng, i % 7 != 0, SampleScale::linear));
    log_sets.push_back(random_set(log_rng, i % 7 != 0, SampleScale::log));
  }
  return {linear_sets, log_sets};
}

inline std::vector<ModelDistanceOptions> every_shaping_option() {
  std::vector<ModelDistanceOptions> all;
  for (ChartMetric metric :
       {ChartMetric::signature_log_l1, ChartMetric::signature_l1, ChartMetric::attributes_l1})
    for (UnmatchedCost unmatched :
         {UnmatchedCost::constant, UnmatchedCost::free, UnmatchedCost::neutral})
      for (RankingMethod method : {RankingMethod::fused, RankingMethod::rcu,
                                   RankingMethod::spectral, RankingMethod::rigid})
        for (int variant = 0; variant < 6; ++variant) {
          ModelDistanceOptions o;
          o.metric = metric;
          o.unmatched = unmatched;
          o.method = method;
          o.rigid_weight = variant % 2 == 0 ? 0.5 : 0;  // the rigid term fused, or not
          o.area_weighted = variant != 1;
          o.attribute_weight = variant == 2 ? 0.5 : 0;
          o.normalise_by_charts = variant == 3;
          o.split_disks_by_extremum = variant == 2 || variant == 3;
          o.containment = variant >= 4;  // partial similarity: sub-graph matching, or
          o.subgraph = variant == 4;     // the plain assignment
          all.push_back(o);
        }
  return all;
}

// Real chart sets: TOSCA's meshes analysed with the defaults, each copied with every sample
// perturbed by up to 5 % (as bench-ranking fills its collections).
inline std::vector<ChartSet> tosca_collection(std::size_t copies_each,
                                              std::vector<ChartSet>& real) {
  const std::string dir = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes";
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<ChartSet> linear;  // perturbed before the log is taken, as samples are analysed
  for (std::size_t i = 0; i < files.size(); i += 4)  // a quarter of them: the suite's time
    if (auto a = analyse_mesh_file(files[i])) {
      real.push_back(analysis_chart_set(*a));
      linear.push_back(analysis_chart_set(*a, SampleScale::linear));
    }
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> noise(0.95f, 1.05f);
  std::vector<ChartSet> out;
  for (std::size_t c = 0; c < copies_each; ++c)
    for (const ChartSet& r : linear) {
      ChartSet s = r;
      for (auto* charts : {&s.disks, &s.annuli})
        for (ChartDescriptor& chart : *charts) {
          Signature samples = chart.samples.values();
          for (float& x : samples) x *= noise(rng);
          chart = chart_descriptor(chart.chart_id, chart.area_ratio, chart.f_span_ratio, samples);
        }
      // The other terms perturbed too, so that copies are not ties at 0 in them.
      for (float& x : s.log_spectrum) x += std::log(noise(rng));
      for (float& x : s.rigid) x *= noise(rng);
      out.push_back(std::move(s));
    }
  return out;
}

}  // namespace reebdex
