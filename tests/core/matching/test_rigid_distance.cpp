// The rigid term in a model distance (core/matching/rigid_distance.h, fused_distance with three
// parts): the method of the rigid term alone, the three-part geometric mean, and models without
// panoramic views (indexed before the term) left out of the fusion or ranked last.
#include <gtest/gtest.h>

#include <cmath>

#include "core/matching/model_distance.h"
#include "core/matching/rigid_distance.h"
#include "core/matching/spectral_distance.h"
#include "support/tagged_chart_set.h"

namespace reebdex {
namespace {

ChartSet shape(float chart, std::vector<float> spectrum, std::vector<float> rigid) {
  ChartSet s = testing::constant_disk(chart);
  s.log_spectrum.assign(spectrum.begin(), spectrum.end());
  s.rigid.assign(rigid.begin(), rigid.end());
  return s;
}

TEST(RigidDistance, IsThePanoramicDistanceOrNoneWhenEitherLacksIt) {
  using Views = std::vector<float>;
  EXPECT_NEAR(rigid_distance(Views{0.5f, 0.25f, 0.25f}, Views{0.25f, 0.5f, 0.25f}), 0,
              1e-12);  // paired
  EXPECT_NEAR(rigid_distance(Views{0.5f, 0.25f, 0.25f}, Views{0.5f, 0.5f, 0.5f}), 0.5, 1e-7);
  EXPECT_EQ(rigid_distance(Views{}, Views{1, 2, 3}), kNoRigidDistance);
  EXPECT_EQ(rigid_distance(Views{1, 2, 3}, Views{1, 2, 3, 4, 5, 6}), kNoRigidDistance);
}

TEST(FusedDistanceWithRigid, IsTheWeightedGeometricMeanOfTheThree) {
  const double intrinsic = fused_distance(0.2, 0.8, 0.95);
  EXPECT_NEAR(fused_distance(0.2, 0.8, 0.4, 0.95, 0.7),
              std::pow(intrinsic, 0.3) * std::pow(0.4, 0.7), 1e-12);
  EXPECT_EQ(fused_distance(0.2, 0.8, 0.4, 0.95, 0), intrinsic);
  EXPECT_EQ(fused_distance(0.2, 0.8, 0.4, 0.95, 1), 0.4);
  // A part one side lacks is left out, the others keep their proportions.
  EXPECT_EQ(fused_distance(0.2, 0.8, kNoRigidDistance, 0.95, 0.7), intrinsic);
  EXPECT_NEAR(fused_distance(0.2, kNoSpectralDistance, 0.4, 0.95, 0.7),
              std::pow(0.2, 0.3) * std::pow(0.4, 0.7), 1e-12);
}

TEST(RigidMethod, RanksByTheRigidPartAndMatchesStillComeWithEveryPart) {
  const ChartSet query = shape(1.0f, {1, 2}, {0.5f, 0.25f, 0.25f});
  const ChartSet model = shape(2.0f, {1, 3}, {0.5f, 0.5f, 0.5f});
  ModelDistanceOptions o;
  o.method = RankingMethod::rigid;
  const ModelDistance d = model_distance(query, model, o);
  EXPECT_NEAR(d.rigid, 0.5, 1e-7);
  EXPECT_EQ(d.distance, d.rigid);
  EXPECT_GT(d.rcu, 0);
  EXPECT_NEAR(d.spectral, 1, 1e-6);
  ASSERT_EQ(d.matches.size(), 1u);
  o.method = RankingMethod::fused;
  o.rigid_weight = 0.6;
  const ModelDistance fused = model_distance(query, model, o);
  EXPECT_EQ(fused.distance,
            fused_distance(fused.rcu, fused.spectral, fused.rigid, o.spectral_weight, 0.6));
  // distance() agrees with distance_with_matches() for every method, rigid among them.
  for (RankingMethod m :
       {RankingMethod::rcu, RankingMethod::spectral, RankingMethod::rigid, RankingMethod::fused}) {
    o.method = m;
    ModelMatcher matcher(o);
    EXPECT_EQ(matcher.distance(query, model), matcher.distance_with_matches(query, model).distance)
        << int(m);
  }
}

TEST(RigidMethod, AModelWithoutPanoramicViewsRanksLastAloneAndIsFusedWithoutThem) {
  const ChartSet query = shape(1.0f, {1, 2}, {0.5f, 0.25f, 0.25f});
  const ChartSet old = shape(2.0f, {1, 3}, {});
  ModelDistanceOptions o;
  o.method = RankingMethod::rigid;
  EXPECT_EQ(model_distance(query, old, o).distance, kNoRigidDistance);
  o.method = RankingMethod::fused;
  o.rigid_weight = 0.6;
  const ModelDistance fused = model_distance(query, old, o);
  EXPECT_EQ(fused.distance, fused_distance(fused.rcu, fused.spectral, o.spectral_weight));
}

}  // namespace
}  // namespace reebdex
