// Ranking's first stage (core/matching/summary_bound.h): the bound from a model's summary is never
// above its distance under any option that shapes the distance, on random sets and on real TOSCA
// ones perturbed in every term; Highway's kernel gives the plain loops' bound; a hand-computed
// case; models lacking a term are left to the second stage; and the ranking through paged
// summaries is the exhaustive one, ties by index included.
#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cmath>
#include <limits>

#include "core/matching/chart_set_pages.h"
#include "core/matching/ranking.h"
#include "core/matching/summary_bound.h"
#include "support/ranking_fixtures.h"

namespace reebdex {
namespace {

constexpr float kMinusInfinity = -std::numeric_limits<float>::infinity();

// Both kernels' bounds of every model of `models` against `query`, with pivots or without.
std::pair<std::vector<float>, std::vector<float>> bounds(
    const ChartSet& query, const std::vector<ChartSet>& models, const ModelDistanceOptions& options,
    std::shared_ptr<const RigidPivots> pivots = nullptr) {
  const SummaryColumns columns(models, pivots);
  const SummaryQuery q = with_pivots(summary_query(query, options), query, pivots.get());
  std::vector<float> simd(models.size()), plain(models.size());
  summary_log_bounds(q, columns, simd);
  summary_log_bounds_plain(q, columns, plain);
  return {simd, plain};
}

// Checks the bounds of `query` against every model under `options`; counts those that bound.
int check_bounds(const ChartSet& query, const std::vector<ChartSet>& models,
                 const ModelDistanceOptions& options,
                 std::shared_ptr<const RigidPivots> pivots = nullptr) {
  const auto [simd, plain] = bounds(query, models, options, pivots);
  ModelMatcher matcher(options);
  int finite = 0;
  for (std::size_t m = 0; m < models.size(); ++m) {
    const double exact = matcher.distance(query, models[m]);
    for (float b : {simd[m], plain[m]}) {
      EXPECT_FALSE(std::isnan(b));
      if (b == kMinusInfinity) continue;
      EXPECT_LE(double(b), std::log(exact))
          << "model " << m << ", method " << int(options.method) << ", metric "
          << int(options.metric) << ", unmatched " << int(options.unmatched);
    }
    // The two kernels agree but for the order of float sums and the logarithm's last bits.
    if (plain[m] == kMinusInfinity) {
      EXPECT_EQ(simd[m], kMinusInfinity) << "model " << m;
    } else {
      EXPECT_NEAR(simd[m], plain[m], 1e-4 * (1 + std::abs(plain[m]))) << "model " << m;
      ++finite;
    }
  }
  return finite;
}

TEST(SummaryBound, NeverAboveTheDistanceOnRandomSetsUnderAnyOption) {
  const auto [linear_sets, log_sets] = random_sets_in_both_scales(60);
  // Pivots chosen from the linear sets serve the log ones too: the triangle inequality holds
  // for any pivot.
  const auto pivots = RigidPivots::chosen_from(linear_sets);
  int finite = 0;
  for (const ModelDistanceOptions& options : every_shaping_option())
    for (SpectralForm form : {SpectralForm::log_l2, SpectralForm::log_l1, SpectralForm::weyl_l2}) {
      ModelDistanceOptions o = options;
      o.spectral_form = form;
      const auto& sets = sample_scale(o.metric) == SampleScale::log ? log_sets : linear_sets;
      for (std::size_t q = 0; q < sets.size(); q += 5)
        finite += check_bounds(sets[q], sets, o, q % 10 == 0 ? pivots : nullptr);
    }
  EXPECT_GT(finite, 10000) << "a bound of -infinity everywhere would exclude nothing";
}

TEST(SummaryBound, NeverAboveTheDistanceOnRealShapes) {
  std::vector<ChartSet> real;
  const std::vector<ChartSet> models = tosca_collection(4, real);  // 25 x 4 = 100
  ASSERT_GE(models.size(), 100u);
  std::size_t finite = 0, checked = 0;
  for (double rigid_weight : {0.0, 0.3, 0.885, 1.0})
    for (RankingMethod method : {RankingMethod::fused, RankingMethod::rcu, RankingMethod::spectral,
                                 RankingMethod::rigid}) {
      ModelDistanceOptions o;
      o.method = method;
      o.rigid_weight = rigid_weight;
      for (const ChartSet& query : real) {
        finite += std::size_t(check_bounds(query, models, o));
        finite += std::size_t(check_bounds(query, models, o, RigidPivots::chosen_from(models)));
        checked += 2 * models.size();
      }
    }
  // Real shapes are far apart in some term: nearly every model gets a finite bound.
  EXPECT_GT(finite, checked * 9 / 10);
}

// Every Highway target the build has and the machine runs (SSE4, AVX2, AVX-512: 4, 8, 16
// lanes, or none) gives the plain loops' bound, on a collection whose size is no whole block,
// some models with a spectrum but no views (their summary marks them by NaN half floats).
TEST(SummaryBound, EveryTargetGivesThePlainBound) {
  std::vector<ChartSet> log_sets = random_sets_in_both_scales(37).second;
  for (std::size_t i = 3; i < log_sets.size(); i += 5) log_sets[i].rigid.clear();
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  for (int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    ASSERT_STREQ(summary_bound_target(), hwy::TargetName(target));
    SCOPED_TRACE(hwy::TargetName(target));
    for (ModelDistanceOptions o : every_shaping_option()) {
      if (o.metric != ChartMetric::signature_log_l1) continue;
      for (std::size_t q = 0; q < log_sets.size(); q += 6)
        check_bounds(log_sets[q], log_sets, o, RigidPivots::chosen_from(log_sets));
    }
  }
  hwy::SetSupportedTargetsForTest(0);
  EXPECT_GE(targets.size(), 2u) << "only one target: the others are not compared";
}

// One chart a side, its 64 samples constant: log lambda 1 against 3, areas 0.5. The assignment
// pairs them at 0.5 * (0.5 + 0.5) * |1 - 3| = 1; the bound lets the query chart pay the least of
// that pair and its unmatched price (1 x 0.5): 0.5.
TEST(SummaryBound, KnownAnswerOnOneChartEach) {
  const auto constant = [](float log_lambda) {
    Signature s;
    s.fill(std::exp(log_lambda));
    return s;
  };
  const auto one_chart = [&](float log_lambda) {
    ChartSet set;
    set.annuli.push_back(chart_descriptor(0, 0.5, 0.5, constant(log_lambda)));
    return set;
  };
  ModelDistanceOptions o;
  o.method = RankingMethod::rcu;
  const ChartSet query = one_chart(1), model = one_chart(3);
  EXPECT_NEAR(ModelMatcher(o).distance(query, model), 1.0, 1e-5);
  const auto [simd, plain] = bounds(query, {model}, o);
  EXPECT_NEAR(std::exp(simd[0]), 0.5, 1e-3);
  EXPECT_NEAR(std::exp(plain[0]), 0.5, 1e-3);
  // The same model with a second annulus: its surplus chart pays its price times its area.
  ChartSet two = model;
  two.annuli.push_back(chart_descriptor(1, 0.25, 0.5, constant(3)));
  EXPECT_NEAR(std::exp(bounds(query, {two}, o).first[0]), 0.5 + 0.25, 1e-3);
}

TEST(SummaryBound, ModelsLackingATermAreLeftToTheSecondStage) {
  std::mt19937 rng(4);
  const ChartSet query = random_set(rng, true);
  ChartSet no_spectrum = random_set(rng, true), no_views = random_set(rng, true);
  no_spectrum.log_spectrum.clear();
  no_views.rigid.clear();
  ModelDistanceOptions o;
  o.rigid_weight = 0.5;
  const auto [simd, plain] = bounds(query, {no_spectrum, no_views, random_set(rng, true)}, o);
  EXPECT_EQ(simd[0], kMinusInfinity);
  EXPECT_EQ(simd[1], kMinusInfinity);
  EXPECT_GT(simd[2], kMinusInfinity);
  EXPECT_EQ(plain[0], kMinusInfinity);
  EXPECT_EQ(plain[1], kMinusInfinity);
  // Partial similarity's sub-graph matching is not bounded by the summary at all.
  const auto partial = bounds(query, {random_set(rng, true)}, partial_options(o)).first;
  EXPECT_EQ(partial[0], kMinusInfinity);
}

// Values past the half float's clamp on both sides: the model's are clamped when stored, so the
// query's must be too, or a difference of 8 in one eigenvalue, or of 1 in one coefficient, reads
// as the distance of the query's value to the clamp.
TEST(SummaryBound, HugeSpectraAndViewsAreClampedOnTheQuerySideToo) {
  std::mt19937 rng(7);
  ChartSet query = random_set(rng, true);
  ChartSet model = query;
  query.log_spectrum[3] = 1e5f;
  model.log_spectrum[3] = 1e5f + 8;
  for (float& x : query.rigid) x = 5000;
  model.rigid = query.rigid;
  model.rigid[0] += 1;
  for (RankingMethod method : {RankingMethod::spectral, RankingMethod::rigid}) {
    ModelDistanceOptions o;
    o.method = method;
    const double exact = ModelMatcher(o).distance(query, model);
    ASSERT_GT(exact, 0.5);
    const auto [simd, plain] = bounds(query, {model}, o);
    EXPECT_LE(double(simd[0]), std::log(exact)) << "method " << int(method);
    EXPECT_LE(double(plain[0]), std::log(exact)) << "method " << int(method);
  }
}

// A group of more than 2048 charts: its count is no longer a whole half float (2051 is stored as
// 2052), and the surplus it implies must not be charged. Identical sets are at distance 0.
TEST(SummaryBound, ChartCountsPastHalfFloatPrecisionChargeNoSurplus) {
  std::mt19937 rng(8);
  ChartSet set;
  for (int i = 0; i < 2051; ++i) set.annuli.push_back(random_chart(rng, i, SampleScale::log));
  ModelDistanceOptions o;
  o.method = RankingMethod::rcu;
  ASSERT_EQ(ModelMatcher(o).distance(set, set), 0.0);
  const auto [simd, plain] = bounds(set, {set}, o);
  EXPECT_EQ(simd[0], kMinusInfinity);
  EXPECT_EQ(plain[0], kMinusInfinity);
}

// Normalised by the chart count: 2049 charts, stored as 2048, would divide by too little.
TEST(SummaryBound, ChartCountsPastHalfFloatPrecisionDivideByNoFewer) {
  std::mt19937 rng(9);
  ChartSet model, query;
  Signature zero, high;
  zero.fill(0);  // stored without rounding: the bound's pair is the exact chart distance
  high.fill(100);
  for (int i = 0; i < 2049; ++i)
    model.annuli.push_back(chart_descriptor(i, 1, 1, zero, SampleScale::linear));
  query.annuli.push_back(chart_descriptor(0, 1, 1, high, SampleScale::linear));
  ModelDistanceOptions o;
  o.method = RankingMethod::rcu;
  o.metric = ChartMetric::signature_l1;
  o.area_weighted = false;
  // Containment by assignment: the model's other charts are free, the query's one is paired (its
  // price is above the pair's).
  o.containment = true, o.subgraph = false;
  o.unmatched_price = 1e6;
  o.normalise_by_charts = true;
  const double exact = ModelMatcher(o).distance(query, model);
  ASSERT_GT(exact, 0);
  const auto [simd, plain] = bounds(query, {model}, o);
  EXPECT_LE(double(simd[0]), std::log(exact));
  EXPECT_LE(double(plain[0]), std::log(exact));
}

// Views of another size than panorama_size() on both sides: the distance compares them (the
// rigid term is fused, at a distance near 0), so the bound cannot leave the term out.
TEST(SummaryBound, ViewsOfAnotherSizeAreNotLeftOutOfTheBound) {
  std::mt19937 rng(10);
  ChartSet query = random_set(rng, true), model = random_set(rng, true);
  query.rigid.assign(6, 1.0f);
  model.rigid.assign(6, 1.0f);
  model.rigid[0] = 1.001f;
  ModelDistanceOptions o;
  o.rigid_weight = 0.5;
  const double exact = ModelMatcher(o).distance(query, model);
  ASSERT_GT(exact, 0);
  const auto [simd, plain] = bounds(query, {model}, o);
  EXPECT_LE(double(simd[0]), std::log(exact));
  EXPECT_LE(double(plain[0]), std::log(exact));
}

TEST(PrunedRanking, PagedSummariesGiveTheExhaustiveAnswerTiesIncluded) {
  std::vector<ChartSet> real;
  std::vector<ChartSet> models = tosca_collection(24, real);  // 25 x 24 = 600
  // Exact copies of some queries scattered over pages: ties, to be ranked by index.
  for (std::size_t i : {3u, 250u, 251u, 517u}) models[i] = real[2];
  for (std::size_t page_size : {256u, 37u}) {
    const SummarisedChartSets fill(models, page_size);
    // The Weyl form has no summary bound: every model passes the first stage, and the ranking
    // bounds them in collection order.
    for (double rigid_weight : {0.0, 0.885, -1.0}) {
      ModelDistanceOptions o;
      o.rigid_weight = std::max(rigid_weight, 0.0);
      if (rigid_weight < 0) {
        o.method = RankingMethod::spectral;
        o.spectral_form = SpectralForm::weyl_l2;
      }
      for (std::size_t q = 0; q < real.size(); ++q)
        for (int k : {1, 4, 10}) {
          RankingWork work;
          const auto pruned = rank_models(real[q], fill.pages(), k, o, 2, &work);
          const auto exhaustive = rank_models_exhaustive(real[q], models, k, o, 2);
          ASSERT_EQ(pruned.size(), exhaustive.size());
          for (std::size_t r = 0; r < pruned.size(); ++r) {
            ASSERT_EQ(pruned[r].index, exhaustive[r].index) << "query " << q << ", rank " << r;
            ASSERT_EQ(pruned[r].distance, exhaustive[r].distance);
          }
          EXPECT_LE(work.refined, work.past_summary);
          EXPECT_LE(work.past_summary, work.models);
        }
    }
  }
}

// Pages with and without summaries, an empty one among them; copies of the query (ties at 0),
// a model whose charts give NaN, huge values and models lacking terms; filters admitting some:
// the pruned ranking is the exhaustive one for every k, from 0 to past the admitted count.
TEST(PrunedRanking, MixedPagesMasksAndOddModelsGiveTheExhaustiveAnswer) {
  std::mt19937 rng(11);
  std::vector<ChartSet> models;
  for (int i = 0; i < 90; ++i) models.push_back(random_set(rng, i % 9 != 0));
  for (std::size_t i : {17u, 39u, 63u}) models[i] = models[5];
  Signature nan_at_3 = models[20].disks.at(0).samples.values(), huge;
  nan_at_3[3] = std::numeric_limits<float>::quiet_NaN();
  models[20].disks.at(0).samples = ChartSamples(nan_at_3);
  huge.fill(1e6f);
  for (ChartDescriptor& c : models[30].annuli) c.samples = ChartSamples(huge);
  for (std::size_t i = 40; i < 50; ++i)  // past the summary's clamp, near each other
    if (!models[i].log_spectrum.empty()) models[i].log_spectrum[0] += 1e5f;
  models[32].disks.clear(), models[32].annuli.clear(), models[32].minimum_disks = 0;
  const std::span<const ChartSet> all(models);
  // The two summarised pages with pivots of their own (a snapshot's pages published before and
  // after its pivots were chosen again): each page is bounded with its own.
  const std::vector<ChartSet> tail(models.begin() + 60, models.end());
  const SummaryColumns first(all.subspan(0, 25), RigidPivots::chosen_from(models)),
      last(all.subspan(60), RigidPivots::chosen_from(tail));
  ASSERT_NE(first.pivots(), nullptr);
  ASSERT_NE(last.pivots(), nullptr);
  const ChartSetPages pages(std::vector<ChartSetPage>{{all.subspan(0, 25), &first},
                                                      {all.subspan(25, 0), nullptr},
                                                      {all.subspan(25, 35), nullptr},
                                                      {all.subspan(60), &last}});
  std::vector<std::uint8_t> admitted(models.size());
  for (std::size_t i = 0; i < models.size(); ++i)
    admitted[i] = i % 3 != 1 && i % 9 != 0;  // none lacking a term
  for (ModelDistanceOptions o : every_shaping_option()) {
    if (o.metric != ChartMetric::signature_log_l1 || o.part_matching()) continue;
    for (std::span<const std::uint8_t> mask : {std::span<const std::uint8_t>(), {admitted}})
      for (std::size_t q : {5u, 41u})
        for (int k : {0, 1, 3, 7, 200}) {
          const auto pruned = rank_models(models[q], pages, k, o, 2, nullptr, mask);
          const auto exhaustive = rank_models_exhaustive(models[q], models, k, o, 2, mask);
          ASSERT_EQ(pruned.size(), exhaustive.size()) << "k " << k;
          for (std::size_t r = 0; r < pruned.size(); ++r) {
            ASSERT_EQ(pruned[r].index, exhaustive[r].index)
                << "query " << q << ", method " << int(o.method) << ", k " << k << ", rank " << r;
            ASSERT_EQ(pruned[r].distance, exhaustive[r].distance);
          }
        }
  }
}

}  // namespace
}  // namespace reebdex
