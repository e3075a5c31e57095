// The lower bound of pruned ranking and the ranking it drives: the bound is never above the
// distance, under every option that shapes the distance, on random chart sets and on real TOSCA
// ones with spectra; pruned ranking gives the exhaustive answer bit for bit (ids, distances and
// parts, ties by index) over hundreds of queries on thousands of perturbed real models, while
// giving far fewer models the full assignment.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "core/matching/distance_bound.h"
#include "core/matching/ranking.h"
#include "core/pipeline/analysis_chart_set.h"
#include "core/pipeline/mesh_analysis.h"

namespace reebdex {
namespace {

ChartDescriptor random_chart(std::mt19937& rng, int id, SampleScale scale) {
  std::uniform_real_distribution<float> lambda(0.001f, 3.0f);
  const float area = lambda(rng) / 30, span = lambda(rng) / 3;
  Signature samples;
  for (float& x : samples) x = lambda(rng);
  return chart_descriptor(id, area, span, samples, scale);
}

ChartSet random_set(std::mt19937& rng, bool spectrum, SampleScale scale = SampleScale::log) {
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
  if (spectrum)  // the panoramic views: three cylinders of two values
    for (int k = 0; k < 6; ++k) s.rigid.push_back(coefficient(rng));
  return s;
}

std::vector<ModelDistanceOptions> every_shaping_option() {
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

TEST(DistanceBound, NeverAboveTheDistanceUnderAnyOption) {
  // The same shapes in both scales (the same draws), each metric ranking its own.
  std::mt19937 linear_rng(15), log_rng(15);
  std::vector<ChartSet> linear_sets, log_sets;
  for (int i = 0; i < 60; ++i) {
    linear_sets.push_back(random_set(linear_rng, i % 7 != 0, SampleScale::linear));
    log_sets.push_back(random_set(log_rng, i % 7 != 0, SampleScale::log));
  }
  int strictly_below = 0, pairs = 0;
  for (const ModelDistanceOptions& options : every_shaping_option()) {
    const std::vector<ChartSet>& sets =
        sample_scale(options.metric) == SampleScale::log ? log_sets : linear_sets;
    DistanceBound bound(options);
    ModelMatcher matcher(options);
    for (const ChartSet& a : sets)
      for (std::size_t j = 0; j < sets.size(); j += 3) {
        const double exact = matcher.distance(a, sets[j]), lower = bound(a, sets[j]);
        ASSERT_LE(lower, exact) << "metric " << int(options.metric) << ", unmatched "
                                << int(options.unmatched) << ", method " << int(options.method);
        strictly_below += lower < exact;
        ++pairs;
      }
  }
  EXPECT_GT(strictly_below, pairs / 4) << "a bound equal to the distance would prune nothing";
}

// Real chart sets: TOSCA's meshes analysed with the defaults, each copied with every sample
// perturbed by up to 5 % (as bench-ranking fills its collections).
std::vector<ChartSet> tosca_collection(std::size_t copies_each, std::vector<ChartSet>& real) {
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
          Signature samples = chart.samples;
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

TEST(PrunedRanking, GivesTheExhaustiveAnswerBitForBit) {
  std::vector<ChartSet> real;
  const std::vector<ChartSet> models = tosca_collection(80, real);  // 25 x 80 = 2,000
  ASSERT_GE(models.size(), 2000u);
  std::size_t refined = 0, bounded = 0;
  int queries = 0;
  // fused as ranking auto makes it of an asset library (mostly rigid), and of a posed set.
  const std::pair<RankingMethod, double> methods[] = {{RankingMethod::fused, 0.0},
                                                      {RankingMethod::fused, 0.885},
                                                      {RankingMethod::rcu, 0.0},
                                                      {RankingMethod::rigid, 0.0}};
  std::size_t nonzero = 0, answers = 0;
  for (auto [method, rigid_weight] : methods) {
    ModelDistanceOptions options;
    options.method = method;
    options.rigid_weight = rigid_weight;
    for (std::size_t q = 0; q < real.size(); ++q)
      for (int k : {1, 10, 50}) {
        RankingWork work;
        const auto pruned = rank_models(real[q], models, k, options, 2, &work);
        const auto exhaustive = rank_models_exhaustive(real[q], models, k, options, 2);
        ASSERT_EQ(pruned.size(), exhaustive.size());
        for (std::size_t r = 0; r < pruned.size(); ++r) {
          ASSERT_EQ(pruned[r].index, exhaustive[r].index) << "query " << q << ", rank " << r;
          ASSERT_EQ(pruned[r].distance, exhaustive[r].distance);
          ASSERT_EQ(pruned[r].rcu, exhaustive[r].rcu);
          ASSERT_EQ(pruned[r].spectral, exhaustive[r].spectral);
          ASSERT_EQ(pruned[r].rigid, exhaustive[r].rigid);
          nonzero += pruned[r].distance > 0;
          ++answers;
        }
        refined += work.refined;
        bounded += work.models;
        ++queries;
      }
  }
  std::printf("%d queries on %zu models: %.1f %% of the models refined\n", queries, models.size(),
              100.0 * double(refined) / double(bounded));
  EXPECT_LT(refined, bounded / 2) << "pruning should spare most of the assignments";
  // Answers of ties at 0 would pass whatever the bound: the copies differ in every term.
  EXPECT_GT(nonzero, answers * 9 / 10);
}

TEST(PrunedRanking, TiesAndDuplicatesRankAsTheScanRanksThem) {
  std::mt19937 rng(3);
  std::vector<ChartSet> models;
  for (int i = 0; i < 700; ++i) models.push_back(random_set(rng, true));
  for (int i : {5, 99, 300, 301, 650}) models[std::size_t(i)] = models[42];
  for (int k : {1, 3, 6, 20}) {
    const auto pruned = rank_models(models[42], models, k, {}, 2);
    const auto exhaustive = rank_models_exhaustive(models[42], models, k, {}, 2);
    ASSERT_EQ(pruned.size(), exhaustive.size());
    for (std::size_t r = 0; r < pruned.size(); ++r) {
      EXPECT_EQ(pruned[r].index, exhaustive[r].index) << "k " << k << ", rank " << r;
      EXPECT_EQ(pruned[r].distance, exhaustive[r].distance);
    }
  }
}

}  // namespace
}  // namespace reebdex
