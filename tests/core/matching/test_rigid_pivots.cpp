// The summary's rigid pivots (core/matching/rigid_pivots.h): chosen farthest first among distinct
// views, none without views; through them the first stage bounds the rigid term by the triangle
// inequality, exactly enough that, on a collection of a few views copied many times (as the
// benchmarks' fills are), ranking by the views lets only the nearest copies past the summary.
#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cmath>
#include <random>
#include <set>

#include "core/matching/chart_set_pages.h"
#include "core/matching/ranking.h"
#include "core/matching/rigid_distance.h"
#include "core/matching/summary_bound.h"
#include "core/signatures/panoramic_views.h"
#include "support/ranking_fixtures.h"

namespace reebdex {
namespace {

// `distinct` random sets, each copied `copies` times in turn (copy i is set i % distinct).
std::vector<ChartSet> copies_of_random_sets(int distinct, int copies) {
  std::mt19937 rng(7);
  std::vector<ChartSet> sets;
  for (int i = 0; i < distinct; ++i) sets.push_back(random_set(rng, true));
  std::vector<ChartSet> out;
  for (int c = 0; c < copies; ++c) out.insert(out.end(), sets.begin(), sets.end());
  return out;
}

TEST(RigidPivots, DistinctViewsFarthestFirstNoneWithoutViews) {
  const std::vector<ChartSet> five = copies_of_random_sets(5, 40);
  const auto pivots = RigidPivots::chosen_from(five);
  // Five distinct views among 200: five pivots, one of each (their distances to each other > 0).
  ASSERT_EQ(pivots->size(), 5);
  std::set<int> which;
  float d[kSummaryPivots];
  for (int m = 0; m < 5; ++m) {
    ASSERT_TRUE(pivots->distances(five[std::size_t(m)].rigid, d));
    for (int p = 0; p < 5; ++p)
      if (d[p] == 0) which.insert(m);
  }
  EXPECT_EQ(which.size(), 5u) << "a view was chosen twice or not at all";
  // Many distinct views: as many pivots as the summary keeps.
  EXPECT_EQ(RigidPivots::chosen_from(copies_of_random_sets(100, 1))->size(), kSummaryPivots);
  // All views alike: one pivot. No views: none.
  EXPECT_EQ(RigidPivots::chosen_from(copies_of_random_sets(1, 30))->size(), 1);
  std::vector<ChartSet> none = copies_of_random_sets(3, 3);
  for (ChartSet& s : none) s.rigid.clear();
  EXPECT_EQ(RigidPivots::chosen_from(none)->size(), 0);
  EXPECT_FALSE(pivots->distances(std::vector<float>(7, 0.5f), d)) << "views of another size";
}

// The sample spreads over the whole collection, not its first kPivotSample models: 1,500 models
// whose first 1,100 have one view and the last 400 twenty others.
TEST(RigidPivots, TheSampleSpansTheWholeCollection) {
  std::vector<ChartSet> models = copies_of_random_sets(1, 1100);
  const std::vector<ChartSet> rest = copies_of_random_sets(20, 20);
  models.insert(models.end(), rest.begin(), rest.end());
  EXPECT_EQ(RigidPivots::chosen_from(models)->size(), 20);
}

// Every Highway target the build has and the machine runs gives panoramic_distance rounded to
// float, the best of the six pairings included.
TEST(RigidPivots, EveryTargetGivesTheRigidDistance) {
  const std::vector<ChartSet> sets = copies_of_random_sets(40, 1);
  std::vector<std::vector<float>> chosen;
  for (int p = 0; p < kSummaryPivots; ++p)
    chosen.emplace_back(sets[std::size_t(p)].rigid.begin(), sets[std::size_t(p)].rigid.end());
  const RigidPivots pivots(chosen);
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  for (int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    SCOPED_TRACE(hwy::TargetName(target));
    for (const ChartSet& s : sets) {
      float d[kSummaryPivots];
      ASSERT_TRUE(pivots.distances(s.rigid, d));
      for (int p = 0; p < kSummaryPivots; ++p) {
        const double exact = panoramic_distance(s.rigid, chosen[std::size_t(p)]);
        EXPECT_EQ(d[p], float(exact));
      }
    }
  }
  hwy::SetSupportedTargetsForTest(0);
  EXPECT_GE(targets.size(), 2u) << "only one target: the others are not compared";
}

// Given too many views, or views of another size, the pivots keep the first kSummaryPivots of
// the right size (distances() writes one a pivot into a buffer of that many).
TEST(RigidPivots, GivenViewsArePivotsUpToTheSummarysCountAndOfTheirSize) {
  const std::vector<ChartSet> sets = copies_of_random_sets(40, 1);
  std::vector<std::vector<float>> given = {std::vector<float>(7, 0.5f)};
  for (const ChartSet& s : sets) given.emplace_back(s.rigid.begin(), s.rigid.end());
  const RigidPivots pivots(given);
  ASSERT_EQ(pivots.size(), kSummaryPivots);
  float d[kSummaryPivots];
  ASSERT_TRUE(pivots.distances(sets[0].rigid, d));
  EXPECT_EQ(d[0], 0) << "the first of the right size is the first pivot";
  EXPECT_GT(d[1], 0);
}

TEST(RigidPivots, AModelThatIsAPivotIsBoundedWithinATenthOfAPercent) {
  const std::vector<ChartSet> models = copies_of_random_sets(12, 20);
  const auto pivots = RigidPivots::chosen_from(models);
  ASSERT_EQ(pivots->size(), 12);
  const SummaryColumns with(models, pivots), without(models);
  std::mt19937 rng(3);
  const ChartSet query = random_set(rng, true);
  ModelDistanceOptions o;
  o.method = RankingMethod::rigid;
  const SummaryQuery q = with_pivots(summary_query(query, o), query, pivots.get());
  ASSERT_EQ(q.pivot_count, 12);
  std::vector<float> tight(models.size()), loose(models.size());
  summary_log_bounds(q, with, tight);
  summary_log_bounds(summary_query(query, o), without, loose);
  for (std::size_t m = 0; m < models.size(); ++m) {
    const double exact = rigid_distance(query.rigid, models[m].rigid);
    EXPECT_LE(std::exp(double(tight[m])), exact) << "model " << m;
    EXPECT_GE(std::exp(double(tight[m])), exact * 0.999) << "model " << m;
    EXPECT_GE(tight[m], loose[m]) << "the pivots loosened the bound of model " << m;
  }
}

TEST(RigidPivots, CopiedViewsLetOnlyTheNearestCopiesPastTheSummary) {
  const std::vector<ChartSet> models = copies_of_random_sets(20, 500);  // 10,000
  std::mt19937 rng(5);
  const ChartSet query = random_set(rng, true);
  // The same pages without pivots: the part sums of random views differ little.
  const std::span<const ChartSet> all(models);
  std::vector<SummaryColumns> plain;
  for (std::size_t at = 0; at < models.size(); at += 256)
    plain.emplace_back(all.subspan(at, std::min<std::size_t>(256, models.size() - at)));
  std::vector<ChartSetPage> plain_pages;
  for (std::size_t p = 0; p < plain.size(); ++p)
    plain_pages.push_back({all.subspan(256 * p, plain[p].size()), &plain[p]});
  const SummarisedChartSets fill(models);
  for (RankingMethod method : {RankingMethod::rigid, RankingMethod::fused}) {
    ModelDistanceOptions o;
    o.method = method;
    o.rigid_weight = 1;  // fused: the views alone, through the fusion's weights
    RankingWork work, unpivoted;
    const auto pruned = rank_models(query, fill.pages(), 10, o, 2, &work);
    rank_models(query, ChartSetPages(plain_pages), 10, o, 2, &unpivoted);
    const auto exhaustive = rank_models_exhaustive(query, models, 10, o, 2);
    ASSERT_EQ(pruned.size(), exhaustive.size());
    for (std::size_t r = 0; r < pruned.size(); ++r) EXPECT_EQ(pruned[r].index, exhaustive[r].index);
    // Only the first batch of the second stage (1,024 a thread, taken before there is a k-th
    // best to exclude by) passes the summary; without pivots nearly every model does.
    EXPECT_LE(work.past_summary, 2048u) << "method " << int(method);
    EXPECT_GT(unpivoted.past_summary, 5000u) << "method " << int(method);
  }
}

// Views far from every pivot (coefficients of 400: a rigid distance past kSummaryFar, which the
// stored distances are clamped to): the query's distances are clamped alike, or their difference
// to the stored ones bounds a model as far as the query is from the pivots, not from the model.
TEST(RigidPivots, ViewsFartherFromThePivotsThanTheSummaryKeepsAreStillBoundedBelow) {
  std::vector<ChartSet> models = copies_of_random_sets(20, 50);  // 1,000
  const auto pivots = RigidPivots::chosen_from(models);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> small(0, 0.01f);
  ChartSet far = models[0];
  for (float& v : far.rigid) v += 400;
  ChartSet query = far;
  for (float& v : query.rigid) v += small(rng);
  models.push_back(far);
  ModelDistanceOptions o;
  o.method = RankingMethod::rigid;
  const SummaryColumns columns(std::span<const ChartSet>(models).last(1), pivots);
  const SummaryQuery q = with_pivots(summary_query(query, o), query, pivots.get());
  ASSERT_GT(q.pivot_count, 0);
  float bound[1];
  summary_log_bounds(q, columns, bound);
  const double exact = rigid_distance(query.rigid, far.rigid);
  ASSERT_GT(rigid_distance(query.rigid, models[1].rigid), double(kSummaryFar));
  EXPECT_LE(std::exp(double(bound[0])), exact);
  // So the ranking finds it among more copies farther from the query than the first stage's
  // first batch takes (2,048 on 2 threads), all bounded alike by the pivots, as the exhaustive
  // ranking does.
  std::uniform_real_distribution<float> farther(0.2f, 0.3f);
  models.pop_back();
  for (int c = 0; c < 2100; ++c) {
    ChartSet copy = far;
    for (float& v : copy.rigid) v += farther(rng);
    models.push_back(std::move(copy));
  }
  models.push_back(far);
  const SummarisedChartSets fill(models);
  const auto pruned = rank_models(query, fill.pages(), 1, o, 2);
  const auto exhaustive = rank_models_exhaustive(query, models, 1, o, 2);
  ASSERT_EQ(exhaustive.size(), 1u);
  EXPECT_EQ(exhaustive[0].index, models.size() - 1);
  ASSERT_EQ(pruned.size(), 1u);
  EXPECT_EQ(pruned[0].index, exhaustive[0].index);
}

// A query made for other pivots than a page's (another collection's, or a page's without any)
// has distances to pivots whose columns the page has not: the bound takes them for none, in both
// kernels.
TEST(RigidPivots, AQueryForOtherPivotsIsBoundedByThePartSumsOnly) {
  const std::vector<ChartSet> models = copies_of_random_sets(12, 4);
  const std::vector<ChartSet> others = copies_of_random_sets(30, 1);
  const auto mine = RigidPivots::chosen_from(models), theirs = RigidPivots::chosen_from(others);
  std::mt19937 rng(13);
  const ChartSet query = random_set(rng, true);
  ModelDistanceOptions o;
  o.method = RankingMethod::rigid;
  const SummaryQuery q = with_pivots(summary_query(query, o), query, theirs.get());
  ASSERT_EQ(q.pivot_count, 30);
  const SummaryColumns unpivoted(models), pivoted(models, mine);
  std::vector<float> simd_expected(models.size()), plain_expected(models.size());
  summary_log_bounds(summary_query(query, o), unpivoted, simd_expected);
  summary_log_bounds_plain(summary_query(query, o), unpivoted, plain_expected);
  for (const SummaryColumns* columns : {&unpivoted, &pivoted}) {
    std::vector<float> simd(models.size()), plain(models.size());
    summary_log_bounds(q, *columns, simd);
    summary_log_bounds_plain(q, *columns, plain);
    EXPECT_EQ(simd, simd_expected);
    EXPECT_EQ(plain, plain_expected);
  }
}

}  // namespace
}  // namespace reebdex
