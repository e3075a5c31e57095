// Ranking: the k nearest models in order, ties by collection index, the same answer on one
// thread or several, and the chart matches of each result.
#include <gtest/gtest.h>

#include <random>

#include "core/matching/ranking.h"

namespace reebdex {
namespace {

ChartDescriptor random_chart(std::mt19937& rng, int id) {
  std::uniform_real_distribution<float> lambda(0.1f, 3.0f);
  const float area = lambda(rng) / 30;
  Signature samples;
  for (float& x : samples) x = lambda(rng);
  return chart_descriptor(id, area, 0, samples);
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
  EXPECT_TRUE(rank_models(models[0], std::vector<ChartSet>{}, 10).empty());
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

// A paged collection (a snapshot's form) ranks as the one vector of the same sets: positions run
// across pages, empty pages included, bit for bit, pruned and exhaustive.
TEST(Ranking, PagesRankAsOneVector) {
  const auto models = collection(1500, 6);
  const std::span<const ChartSet> all(models);
  const ChartSetPages pages(std::vector<ChartSetPage>{{all.subspan(0, 7)},
                                                      {all.subspan(7, 0)},
                                                      {all.subspan(7, 600)},
                                                      {all.subspan(607, 1)},
                                                      {all.subspan(608, 892)},
                                                      {all.subspan(1500, 0)}});
  ASSERT_EQ(pages.size(), models.size());
  for (std::size_t i : {0u, 6u, 7u, 606u, 607u, 608u, 1499u}) EXPECT_EQ(&pages[i], &models[i]);
  for (std::size_t q : {0u, 7u, 607u, 1499u}) {
    const auto flat = rank_models(models[q], models, 20, {}, 2);
    const auto paged = rank_models(models[q], pages, 20, {}, 2);
    const auto scanned = rank_models_exhaustive(models[q], pages, 20, {}, 2);
    ASSERT_EQ(flat.size(), paged.size());
    ASSERT_EQ(flat.size(), scanned.size());
    for (std::size_t r = 0; r < flat.size(); ++r) {
      EXPECT_EQ(flat[r].index, paged[r].index);
      EXPECT_EQ(flat[r].distance, paged[r].distance);
      EXPECT_EQ(flat[r].index, scanned[r].index);
    }
  }
}

}  // namespace
}  // namespace reebdex
