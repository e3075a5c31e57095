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

// Past the first batch of block bounds, a model the k-th best cannot exclude is matched as soon
// as it is bounded. That happens where the query's cluster of near copies is larger than a batch
// (1,024 models on one thread) and only the match tells them apart, as in the HTTP benchmark's
// fill: 1,200 copies of each of 16 TOSCA models, their samples perturbed by up to 5 % and their
// spectra and views as they are, every other one an exact twin (ties by index), queried by 6
// others. The answer is still the exhaustive one, and the path is taken.
TEST(PrunedRanking, ModelsMatchedAtOnceGiveTheExhaustiveAnswer) {
  std::vector<ChartSet> real;
  tosca_collection(0, real);
  const std::size_t sources = 16, queries = 6;
  ASSERT_GE(real.size(), sources + queries);
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> noise(0.95f, 1.05f);
  std::vector<ChartSet> models;
  for (int c = 0; c < 1200; ++c)
    for (std::size_t source = 0; source < sources; ++source) {
      ChartSet copy = real[source];
      for (auto* charts : {&copy.disks, &copy.annuli})
        for (ChartDescriptor& chart : *charts) {
          Signature samples = chart.samples.values();  // log lambda
          for (float& x : samples) x = std::exp(x) * noise(rng);
          chart = chart_descriptor(chart.chart_id, chart.area_ratio, chart.f_span_ratio, samples);
        }
      // Every other copy is its predecessor's twin: ties at every rank, told apart by index.
      models.push_back(c % 2 == 1 ? models[models.size() - sources] : std::move(copy));
    }
  std::size_t at_once = 0, unbounded = 0;
  for (double rigid_weight : {0.0, 0.885}) {
    ModelDistanceOptions options;
    options.rigid_weight = rigid_weight;
    for (std::size_t q = sources; q < sources + queries; ++q) {
      // One thread: two bound 2,048 models at a time, more than the query's cluster.
      RankingWork work;
      const auto pruned = rank_models(real[q], models, 10, options, 1, &work);
      const auto exhaustive = rank_models_exhaustive(real[q], models, 10, options, 1);
      ASSERT_EQ(pruned.size(), exhaustive.size());
      for (std::size_t r = 0; r < pruned.size(); ++r) {
        ASSERT_EQ(pruned[r].index, exhaustive[r].index) << "query " << q << ", rank " << r;
        ASSERT_EQ(pruned[r].distance, exhaustive[r].distance);
      }
      ASSERT_LE(work.matched_at_once, work.refined);
      ASSERT_LE(work.unbounded, work.matched_at_once);
      // Skipping the bound refines more only where it spares few: never most of the collection
      // (as a rule judged on the first batches, against a loose k-th best, once did).
      ASSERT_LT(work.refined, models.size() / 4) << "query " << q;
      at_once += work.matched_at_once;
      unbounded += work.unbounded;
      std::printf(
          "rigid weight %.3f, query %zu: %zu refined, %zu at once, %zu without a block bound\n",
          rigid_weight, q, work.refined, work.matched_at_once, work.unbounded);
    }
  }
  EXPECT_GT(at_once, 0u) << "no model was matched at once: the test misses the path";
  // The block bound spares none of a cluster of near copies: past a batch, most are matched
  // without it (BlockBoundYield).
  EXPECT_GT(unbounded, 0u)
      << "no model was matched without its block bound: the test misses the path";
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
