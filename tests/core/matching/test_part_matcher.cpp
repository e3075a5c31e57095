// Partial similarity's sub-graph matching (core/matching/part_matcher.h) and the piece distance
// it compares tips with (core/matching/piece_distance.h), on chart sets made by hand whose best
// match is known.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/matching/model_distance.h"
#include "core/matching/part_matcher.h"
#include "core/matching/piece_distance.h"

namespace reebdex {
namespace {

// A chart whose lambda at radius r (in units of the whole's span) is g(r), read up to `span`:
// the signature of a tip's disk cut short at `span` of the whole's length.
ChartDescriptor profile_chart(int id, const std::function<double(double)>& g, double span,
                              float area = 0.2f) {
  Signature samples;
  for (int i = 0; i < kSignatureSamples; ++i)
    samples[i] = float(g(span * (i + 1) / kSignatureSamples));
  return chart_descriptor(id, area, span, samples, SampleScale::log);
}

ChartDescriptor flat_chart(int id, float lambda, float area = 0.2f) {
  Signature samples;
  samples.fill(lambda);
  return chart_descriptor(id, area, 0.2f, samples, SampleScale::log);
}

ChartDescriptor with_nodes(ChartDescriptor c, int lower, int upper) {
  c.lower_node = lower;
  c.upper_node = upper;
  return c;
}

double tube(double r) {
  return 1 / (1 + 4 * r);
}  // a limb: lambda falls as the ball grows
double blob(double r) {
  return 1 + r;
}  // a bulb: it rises

ModelDistanceOptions partial() {
  return partial_options(ModelDistanceOptions{});
}

TEST(PieceDistance, AChartCutShortIsNearTheWholeItIsAPieceOf) {
  const ChartDescriptor whole = profile_chart(0, tube, 1.0);
  const ChartDescriptor half = profile_chart(1, tube, 0.5);  // t = 1/2, on the grid of scales
  const ChartDescriptor odd = profile_chart(2, tube, 0.3);   // t = 0.3, between two of them
  EXPECT_LT(piece_distance(half, whole), 2e-3);              // linear interpolation between samples
  EXPECT_LT(piece_distance(odd, whole), 0.01);
  // Compared as whole charts they are far apart: that is what the piece distance is for.
  EXPECT_GT(chart_distance(half, whole, ChartMetric::signature_log_l1), 0.2);
  // Another profile is far at every scale.
  EXPECT_GT(piece_distance(profile_chart(3, blob, 0.5), whole), 0.2);
}

TEST(PieceDistance, ALimitBelowEveryScaleIsReturnedAsIs) {
  const ChartDescriptor whole = profile_chart(0, tube, 1.0);
  const ChartDescriptor other = profile_chart(1, blob, 0.5);
  const double exact = piece_distance(other, whole);
  EXPECT_DOUBLE_EQ(piece_distance(other, whole, exact / 2), exact / 2);
  EXPECT_DOUBLE_EQ(piece_distance(other, whole, 2 * exact), exact);
}

// The query: a tip's disk cut short (q0) touching an annulus (q1). The model holds an exact copy
// of the tip (m0) whose neighbour m1 looks nothing like q1, and elsewhere an exact copy of the
// annulus (m2) touching a slightly different tip (m3). Without the constraint both exact
// copies are taken, which do not touch (as the same model without nodes shows, below); the
// sub-graph matching must take m3 and m2, which do.
struct TouchingCase {
  ChartSet query, model;
  TouchingCase() {
    query.disks = {with_nodes(profile_chart(10, tube, 0.5, 0.6f), 100, 101)};
    query.minimum_disks = 1;
    query.annuli = {with_nodes(flat_chart(11, 2.0f, 0.4f), 101, 102)};
    const auto near_tube = [](double r) { return tube(r) * 1.1; };
    model.disks = {with_nodes(profile_chart(0, tube, 1.0), 0, 1),
                   with_nodes(profile_chart(3, near_tube, 1.0), 7, 6)};
    model.minimum_disks = 2;
    model.annuli = {with_nodes(flat_chart(1, 9.0f), 1, 2), with_nodes(flat_chart(2, 2.0f), 6, 5)};
  }
};

TEST(PartMatcher, MatchedModelChartsTouchAsTheQuerysDo) {
  const TouchingCase c;
  const ModelDistance d = model_distance(c.query, c.model, partial());
  ASSERT_EQ(d.matches.size(), 2u);
  EXPECT_EQ(d.matches[0].query_chart, 10);
  EXPECT_EQ(d.matches[0].model_chart, 3);  // the tip beside the annulus, not the exact copy
  EXPECT_EQ(d.matches[1].query_chart, 11);
  EXPECT_EQ(d.matches[1].model_chart, 2);
  // The tip is not the exact copy: at most log 1.1 a sample (at the same scale) times its area
  // 0.6, less at the best scale; the annulus is exact.
  EXPECT_GT(d.distance, 1e-3);
  EXPECT_LT(d.distance, 0.6 * std::log(1.1) + 1e-3);
}

TEST(PartMatcher, WithoutNodesTheModelIsMatchedWithoutAdjacency) {
  TouchingCase c;  // a model stored before schema 7: no nodes
  for (auto* charts : {&c.model.disks, &c.model.annuli})
    for (ChartDescriptor& m : *charts) m.lower_node = m.upper_node = -1;
  const ModelDistance d = model_distance(c.query, c.model, partial());
  ASSERT_EQ(d.matches.size(), 2u);
  EXPECT_EQ(d.matches[0].model_chart, 0);
  EXPECT_EQ(d.matches[1].model_chart, 2);
  EXPECT_LT(d.distance, 1e-3);
}

TEST(PartMatcher, ChartsOverTheCutAreLeftOutAndTheModelsRestIsFree) {
  TouchingCase c;
  // A chart over the cut's cap, unlike anything in the model: it costs nothing, matches nothing.
  ChartDescriptor cap = with_nodes(flat_chart(12, 50.0f, 0.5f), 102, 103);
  cap.over_cut = true;
  const double before = model_distance(c.query, c.model, partial()).distance;
  c.query.annuli.push_back(cap);
  const ModelDistance d = model_distance(c.query, c.model, partial());
  EXPECT_DOUBLE_EQ(d.distance, before);
  for (const ChartMatch& m : d.matches) EXPECT_NE(m.query_chart, 12);
  // The same chart not over the cut is the query's own: left over, it costs its area share
  // times the partial price.
  c.query.annuli.back().over_cut = false;
  EXPECT_NEAR(model_distance(c.query, c.model, partial()).distance,
              before + 0.5 * kPartialUnmatchedPrice, 1e-6);
}

// A part whose charts are nearly all over the cut (a flat sheet: the cap's fan crosses every
// level of f) is matched whole, not scored 0 against every model with nothing matched.
TEST(PartMatcher, APartAlmostAllOverTheCutIsMatchedWhole) {
  TouchingCase c;
  for (auto* charts : {&c.query.disks, &c.query.annuli})
    for (ChartDescriptor& q : *charts) q.over_cut = true;
  const ModelDistance d = model_distance(c.query, c.model, partial());
  EXPECT_EQ(d.matches.size(), 2u);
  EXPECT_GT(d.distance, 0);
  // One chart of 0.4 of the area away from the cut is enough to be judged by alone.
  c.query.annuli[0].over_cut = false;
  const ModelDistance alone = model_distance(c.query, c.model, partial());
  ASSERT_EQ(alone.matches.size(), 1u);
  EXPECT_EQ(alone.matches[0].query_chart, 11);
}

TEST(PartMatcher, AQueryOfTooManyChartsIsRefused) {
  ChartSet query;
  for (std::size_t i = 0; i < kMaxPartCharts; ++i) query.annuli.push_back(flat_chart(int(i), 1.0f));
  EXPECT_FALSE(part_query_error(query));
  query.annuli.push_back(flat_chart(99, 1.0f));
  ASSERT_TRUE(part_query_error(query));
  EXPECT_EQ(part_query_error(query)->code, "part_too_complex");
}

TEST(PartMatcher, ATipIsNeverMatchedWithADiskAroundAMaximum) {
  ChartSet query, model;
  query.disks = {profile_chart(0, tube, 0.5, 0.3f)};
  query.minimum_disks = 1;
  model.disks = {profile_chart(5, tube, 1.0)};  // the same profile, but around a maximum of f
  model.minimum_disks = 0;
  const ModelDistance d = model_distance(query, model, partial());
  EXPECT_TRUE(d.matches.empty());
  // The tip left over: its share of the query at the partial price.
  EXPECT_NEAR(d.distance, 0.3 * kPartialUnmatchedPrice, 1e-6);
}

TEST(PartMatcher, ALargeQueryStaysWithinItsBudgetAndIsRepeatable) {
  // 24 charts against 40, all alike, all touching in a chain: far more matchings than the budget.
  ChartSet query, model;
  for (int i = 0; i < 24; ++i)
    query.annuli.push_back(with_nodes(flat_chart(i, 1.0f + 0.01f * float(i % 5), 0.04f), i, i + 1));
  for (int j = 0; j < 40; ++j)
    model.annuli.push_back(with_nodes(flat_chart(j, 1.0f + 0.01f * float(j % 3)), j, j + 1));
  ModelMatcher matcher(partial());  // one matcher, as a ranking thread keeps it
  const ModelDistance first = matcher.distance_with_matches(query, model);
  const ModelDistance again = matcher.distance_with_matches(query, model);
  EXPECT_DOUBLE_EQ(first.distance, again.distance);
  ASSERT_EQ(first.matches.size(), again.matches.size());
  for (std::size_t i = 0; i < first.matches.size(); ++i)
    EXPECT_EQ(first.matches[i].model_chart, again.matches[i].model_chart);
  // Far better than leaving the whole query over (24 x 0.04 x the price): every chart has a model
  // chart within 0.02 of it, and the chain of touching charts can follow the model's chain.
  EXPECT_LT(first.distance, 0.5 * 24 * 0.04 * kPartialUnmatchedPrice);
  EXPECT_GE(first.matches.size(), 12u);
  // Another query between, then this one again: the matcher's tables are the query's own.
  ChartSet other;
  other.annuli = {flat_chart(0, 5.0f, 1.0f)};
  EXPECT_NEAR(matcher.distance(other, model), kPartialUnmatchedPrice, 1e-6);
  EXPECT_DOUBLE_EQ(matcher.distance(query, model), first.distance);
}

}  // namespace
}  // namespace reebdex
