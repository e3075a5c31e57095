// The model distance: chart sets matched disks with disks and annuli with annuli by an optimal
// assignment, left-over charts priced, totals normalised by the larger chart count.
#include <gtest/gtest.h>

#include <cmath>

#include "core/matching/model_distance.h"

namespace reebdex {
namespace {

// Linear samples unless asked: the metric of most tests here is the paper's.
ChartDescriptor chart(int id, float lambda, float area = 0.1f, float span = 0.2f,
                      SampleScale scale = SampleScale::linear) {
  Signature samples;
  samples.fill(lambda);
  return chart_descriptor(id, area, span, samples, scale);
}

ChartDescriptor log_chart(int id, float lambda) {
  return chart(id, lambda, 0.1f, 0.2f, SampleScale::log);
}

ModelDistanceOptions plain_l1(double price = 1.0) {
  ModelDistanceOptions o;
  o.metric = ChartMetric::signature_l1;
  o.unmatched = UnmatchedCost::constant;
  o.unmatched_price = price;
  o.normalise_by_charts = false;
  o.area_weighted = false;
  return o;
}

TEST(ModelDistance, IdenticalSetsAreAtZero) {
  for (ChartMetric m :
       {ChartMetric::signature_l1, ChartMetric::signature_log_l1, ChartMetric::attributes_l1}) {
    const SampleScale s = sample_scale(m);
    ChartSet a{{chart(0, 0.5f, 0.1f, 0.2f, s), chart(1, 0.8f, 0.1f, 0.2f, s)},
               {chart(2, 3.0f, 0.1f, 0.2f, s)}};
    ModelDistanceOptions o;
    o.metric = m;
    EXPECT_DOUBLE_EQ(model_distance(a, a, o).distance, 0);
  }
}

TEST(ModelDistance, OptimalAssignmentNotGreedy) {
  // Greedy would pair 0.5-0.55 (0.05) then 0.9-0.4 (0.5): 0.55. Optimal: 0.5-0.4 and 0.9-0.55:
  // 0.1 + 0.35 = 0.45.
  ChartSet a{{chart(0, 0.5f), chart(1, 0.9f)}, {}};
  ChartSet b{{chart(0, 0.55f), chart(1, 0.4f)}, {}};
  const ModelDistance d = model_distance(a, b, plain_l1());
  EXPECT_NEAR(d.distance, 0.45, 1e-6);
  ASSERT_EQ(d.matches.size(), 2u);
}

TEST(ModelDistance, DisksNeverMatchAnnuli) {
  // a's disk looks exactly like b's annulus, but types must not mix: the disk is matched with
  // b's disk (cost 1.0) and nothing is left over.
  ChartSet a{{chart(0, 2.0f)}, {chart(1, 1.0f)}};
  ChartSet b{{chart(5, 1.0f)}, {chart(6, 2.0f)}};
  const ModelDistance d = model_distance(a, b, plain_l1());
  EXPECT_NEAR(d.distance, 2.0, 1e-6);
  for (const ChartMatch& m : d.matches)
    EXPECT_TRUE((m.query_chart == 0 && m.model_chart == 5) ||
                (m.query_chart == 1 && m.model_chart == 6));
}

TEST(ModelDistance, LeftOverChartsPayThePrice) {
  ChartSet a{{chart(0, 0.5f), chart(1, 0.7f)}, {}};
  ChartSet b{{chart(0, 0.5f), chart(1, 0.7f), chart(2, 0.9f)}, {chart(3, 4.0f)}};
  EXPECT_NEAR(model_distance(a, b, plain_l1(0.25)).distance, 2 * 0.25, 1e-6);
  ModelDistanceOptions free = plain_l1();
  free.unmatched = UnmatchedCost::free;
  EXPECT_NEAR(model_distance(a, b, free).distance, 0, 1e-9);
  ModelDistanceOptions normalised = plain_l1(0.25);
  normalised.normalise_by_charts = true;  // by max(2, 4) charts
  EXPECT_NEAR(model_distance(a, b, normalised).distance, 0.5 / 4, 1e-6);
}

TEST(ModelDistance, NeutralPriceIsTheDistanceToAVanishingChart) {
  ChartSet a{{chart(0, 0.5f)}, {}};
  ChartSet b{{chart(0, 0.5f), chart(1, 0.8f)}, {}};
  ModelDistanceOptions o = plain_l1();
  o.unmatched = UnmatchedCost::neutral;
  EXPECT_NEAR(model_distance(a, b, o).distance, 0.8, 1e-6);
}

TEST(ModelDistance, AreaWeightingScalesByMeanArea) {
  ChartSet a{{chart(0, 0.5f, 0.2f)}, {}};
  ChartSet b{{chart(0, 0.7f, 0.4f)}, {}};
  ModelDistanceOptions o = plain_l1();
  o.area_weighted = true;
  EXPECT_NEAR(model_distance(a, b, o).distance, 0.2 * 0.3, 1e-6);
}

TEST(ModelDistance, LogMetricCountsRatiosEqually) {
  // lambda 1 -> 2 and 100 -> 200 are the same ratio: equal log distances, very unequal L1.
  ChartDescriptor one = log_chart(0, 1), two = log_chart(0, 2), hundred = log_chart(0, 100),
                  two_hundred = log_chart(0, 200);
  EXPECT_NEAR(chart_distance(one, two, ChartMetric::signature_log_l1),
              chart_distance(hundred, two_hundred, ChartMetric::signature_log_l1), 1e-6);
  EXPECT_NEAR(chart_distance(one, two, ChartMetric::signature_log_l1), std::log(2.0), 1e-6);
  EXPECT_NEAR(chart_distance(chart(0, 100), chart(0, 200), ChartMetric::signature_l1), 100, 1e-4);
}

TEST(ModelDistance, AttributesMetricIsTheHbaBaseline) {
  ChartDescriptor a = chart(0, 1, 0.1f, 0.3f), b = chart(0, 5, 0.25f, 0.2f);
  EXPECT_NEAR(chart_distance(a, b, ChartMetric::attributes_l1), 0.15 + 0.1, 1e-6);
}

TEST(ModelDistance, MatcherReuseGivesTheSameAnswers) {
  ChartSet a{{chart(0, 0.5f), chart(1, 0.9f), chart(2, 0.1f)}, {chart(3, 2.0f)}};
  ChartSet b{{chart(0, 0.55f), chart(1, 0.4f)}, {chart(2, 2.5f), chart(3, 1.0f)}};
  ModelMatcher matcher(plain_l1());
  const double first = matcher.distance(a, b);
  matcher.distance(b, a);
  EXPECT_DOUBLE_EQ(matcher.distance(a, b), first);
  EXPECT_DOUBLE_EQ(model_distance(a, b, plain_l1()).distance, first);
}

// A ranking computes a model's spectral and rigid terms once and gives them to its bound and its
// distance: given them, the distance is the distance, under every method; given other terms, it
// is made of those (so the terms given are the ones used, not computed again).
TEST(ModelDistance, GivenItsShapeTermsTheDistanceIsTheDistance) {
  ChartSet a{{log_chart(0, 0.5f), log_chart(1, 0.8f)}, {log_chart(2, 3.0f)}};
  ChartSet b{{log_chart(0, 0.6f)}, {log_chart(1, 2.0f), log_chart(2, 1.0f)}};
  a.log_spectrum = {0.1f, 0.9f, 1.4f};
  b.log_spectrum = {0.2f, 0.7f, 1.9f};
  a.rigid = {0.1f, 0.2f, 0.3f};
  b.rigid = {0.3f, 0.1f, 0.4f};
  for (RankingMethod method :
       {RankingMethod::fused, RankingMethod::rcu, RankingMethod::spectral, RankingMethod::rigid}) {
    ModelDistanceOptions o;
    o.method = method;
    o.rigid_weight = 0.5;
    ModelMatcher matcher(o);
    const ShapeTerms terms = shape_terms(a, b, o);
    EXPECT_EQ(matcher.distance(a, b, terms), matcher.distance(a, b));
    const ShapeTerms doubled{2 * terms.spectral, 2 * terms.rigid};
    if (method != RankingMethod::rcu) {
      EXPECT_NE(matcher.distance(a, b, doubled), matcher.distance(a, b));
    }
  }
}

// Partial similarity: a query that is a piece of a model (some of its charts) is at zero from it
// under containment, while the global distance prices the model's other charts; the query's own
// left-over charts cost their area share; and a pair is weighted by the query chart's area alone.
TEST(ModelDistance, ContainmentFreesTheRestOfTheModelNotTheRestOfTheQuery) {
  ModelDistanceOptions global;
  global.metric = ChartMetric::signature_l1;
  global.unmatched = UnmatchedCost::constant;
  global.method = RankingMethod::rcu;
  const ModelDistanceOptions partial = partial_options(global);
  EXPECT_TRUE(partial.containment);
  EXPECT_EQ(partial.method, RankingMethod::rcu);
  const ChartSet whole{{chart(0, 0.5f, 0.2f), chart(1, 0.9f, 0.3f), chart(2, 1.4f, 0.1f)},
                       {chart(3, 2.0f, 0.4f)}};
  const ChartSet piece{{chart(7, 0.9f, 0.6f)}, {chart(8, 2.0f, 0.4f)}};
  EXPECT_DOUBLE_EQ(model_distance(piece, whole, partial).distance, 0);
  EXPECT_GT(model_distance(piece, whole, global).distance, 0.25);  // two disks left over
  // The query's own extra disk (area 0.3) costs its share at the partial price: 0.05 x 0.3.
  const ChartSet more{{chart(7, 0.9f, 0.3f), chart(9, 0.9f, 0.3f)}, {chart(8, 2.0f, 0.4f)}};
  const ChartSet two_disks{{chart(0, 0.9f, 0.2f)}, {chart(3, 2.0f, 0.4f)}};
  EXPECT_NEAR(model_distance(more, two_disks, partial).distance, 0.3 * kPartialUnmatchedPrice,
              1e-6);
  // A pair costs |0.9 - 0.5| x the query chart's area 0.6, whatever the model chart's area (at a
  // price that makes the pair worth it).
  ModelDistanceOptions dear = partial;
  dear.unmatched_price = 1;
  const ChartSet one{{chart(7, 0.9f, 0.6f)}, {}};
  const ChartSet other{{chart(0, 0.5f, 0.01f), chart(1, 3.0f, 0.5f)}, {}};
  EXPECT_NEAR(model_distance(one, other, dear).distance, 0.4 * 0.6, 1e-6);
  // At the partial price the pair costs more than leaving the chart over: 0.05 x 0.6.
  EXPECT_NEAR(model_distance(one, other, partial).distance, kPartialUnmatchedPrice * 0.6, 1e-6);
}

}  // namespace
}  // namespace reebdex
