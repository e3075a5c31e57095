// Ranking: the k nearest models in order, ties by collection index, the same answer on one
// thread or several, and the chart matches of each result.
#include <gtest/gtest.h>

#include <random>

#include "core/matching/ranking.h"

namespace reebdex {
namespace {

ChartDescriptor random_chart(std::mt19937& rng, int id) {
  std::uniform_real_distribution<float> lambda(0.1f, 3.0f);
  ChartDescriptor c;
  c.chart_id = id;
  c.area_ratio = lambda(rng) / 30;
  for (float& x : c.signature) x = lambda(rng);
  compute_log_signature(c);
  return c;
}

ChartSet random_set(std::mt19937& rng) {
  std::uniform_int_distribution<int> count(1, 8);
  ChartSet s;
  int id = 0;
  for (int i = count(rng); i > 0; --i) s.disks.push_back(random_chart(rng, id++));
  for (int i = count(rng) / 2; i > 0; --i) s.annuli.push_back(random_chart(rng, id++));
  s.minimum_disks = s.disks.size();
  return s;
}

std::vector<ChartSet> collection(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<ChartSet> out;
  for (int i = 0; i < n; ++i) out.push_back(random_set(rng));
  return out;
}

TEST(Ranking, TopKIsSortedAndMatchesTheFullScan) {
  const auto models = collection(300, 1);
  const ChartSet& query = models[17];
  const auto ranked = rank_models(query, models, 10);
  ASSERT_EQ(ranked.size(), 10u);
  EXPECT_EQ(ranked[0].index, 17);
  EXPECT_DOUBLE_EQ(ranked[0].distance, 0);
  const auto all = distances_to_all(query, models);
  for (std::size_t r = 1; r < ranked.size(); ++r)
    EXPECT_LE(ranked[r - 1].distance, ranked[r].distance);
  int closer = 0;
  for (double d : all) closer += d < ranked.back().distance;
  EXPECT_LE(closer, 9);
}

TEST(Ranking, TiesRankByCollectionIndex) {
  auto models = collection(20, 2);
  models[12] = models[3];
  models[7] = models[3];
  const auto ranked = rank_models(models[3], models, 3);
  ASSERT_EQ(ranked.size(), 3u);
  EXPECT_EQ(ranked[0].index, 3);
  EXPECT_EQ(ranked[1].index, 7);
  EXPECT_EQ(ranked[2].index, 12);
}

TEST(Ranking, SeveralThreadsGiveTheSameAnswer) {
  const auto models = collection(3000, 3);
  const auto one = rank_models(models[5], models, 50, {}, 1);
  const auto two = rank_models(models[5], models, 50, {}, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t r = 0; r < one.size(); ++r) {
    EXPECT_EQ(one[r].index, two[r].index);
    EXPECT_DOUBLE_EQ(one[r].distance, two[r].distance);
  }
}

TEST(Ranking, KLargerThanTheCollectionOrZero) {
  const auto models = collection(5, 4);
  EXPECT_EQ(rank_models(models[0], models, 100).size(), 5u);
  EXPECT_TRUE(rank_models(models[0], models, 0).empty());
  EXPECT_TRUE(rank_models(models[0], {}, 10).empty());
}

TEST(Ranking, ResultsCarryValidChartMatches) {
  const auto models = collection(50, 5);
  for (const RankedModel& r : rank_models(models[9], models, 5)) {
    const ChartSet& m = models[r.index];
    EXPECT_EQ(r.matches.size(), std::min(models[9].disks.size(), m.disks.size()) +
                                    std::min(models[9].annuli.size(), m.annuli.size()));
    for (const ChartMatch& match : r.matches) {
      EXPECT_GE(match.model_chart, 0);
      EXPECT_LT(match.model_chart, int(m.size()));
    }
  }
}

}  // namespace
}  // namespace reebdex
