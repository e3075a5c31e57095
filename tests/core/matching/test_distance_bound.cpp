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
#include "support/ranking_fixtures.h"

namespace reebdex {
namespace {

TEST(DistanceBound, NeverAboveTheDistanceUnderAnyOption) {
  // The same shapes in both scales (the same draws), each metric ranking its own.
  const auto [linear_sets, log_sets] = random_sets_in_both_scales(60);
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
