// The spectral term and its fusion with the charts' matching: the distance between log spectra in
// each form, the geometric-mean fusion (whose ranking no rescaling of either part changes), and
// what the matcher computes for each ranking method, with and without spectra.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/matching/distance_bound.h"
#include "core/matching/model_distance.h"
#include "core/matching/ranking.h"
#include "core/matching/spectral_distance.h"
#include "core/signatures/laplace_spectrum.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

constexpr double kNone = std::numeric_limits<double>::max();

ChartSet one_disk(float lambda, std::vector<double> eigenvalues) {
  ChartSet s;
  Signature signature{};
  signature.fill(lambda);
  s.disks.push_back(chart_descriptor(0, 1.0, 0.5, signature));
  s.minimum_disks = 1;
  const std::vector<float> logs = log_spectrum(eigenvalues);
  s.log_spectrum.assign(logs.begin(), logs.end());
  return s;
}

TEST(SpectralDistance, IsTheEuclideanDistanceOfTheLogarithms) {
  const auto a = log_spectrum({1, 2, 4}), b = log_spectrum({2, 2, 1});
  EXPECT_NEAR(spectral_distance(a, b),
              std::sqrt(std::pow(std::log(2.0), 2) + std::pow(std::log(4.0), 2)), 1e-6);
  EXPECT_EQ(spectral_distance(a, a), 0.0);
  EXPECT_EQ(spectral_distance(a, b), spectral_distance(b, a));
}

// The ratio of eigenvalues counts, not their size: the same factor on a low and a high one.
TEST(SpectralDistance, SameRatioCountsTheSameAtAnyEigenvalue) {
  EXPECT_NEAR(spectral_distance(log_spectrum({10, 1000}), log_spectrum({20, 1000})),
              spectral_distance(log_spectrum({10, 1000}), log_spectrum({10, 2000})), 1e-6);
}

TEST(SpectralDistance, WithoutASpectrumOnEitherSideItIsTheLargestDouble) {
  for (SpectralForm form : {SpectralForm::log_l2, SpectralForm::log_l1, SpectralForm::weyl_l2}) {
    EXPECT_EQ(spectral_distance({}, log_spectrum({1, 2}), form), kNone);
    EXPECT_EQ(spectral_distance(log_spectrum({1, 2}), {}, form), kNone);
  }
}

TEST(SpectralDistance, LogL1IsTheSumOfTheAbsoluteLogRatios) {
  const auto a = log_spectrum({1, 2, 4}), b = log_spectrum({2, 2, 1});
  EXPECT_NEAR(spectral_distance(a, b, SpectralForm::log_l1), std::log(2.0) + std::log(4.0), 1e-6);
  EXPECT_EQ(spectral_distance(a, a, SpectralForm::log_l1), 0.0);
}

// ShapeDNA with Reuter's normalisation: the eigenvalues themselves, each divided by its rank
// (from 1), so that Weyl's linear growth does not let the highest outweigh the rest.
TEST(SpectralDistance, WeylIsTheEuclideanDistanceOfTheEigenvaluesOverTheirRank) {
  const auto a = log_spectrum({10, 20, 30}), b = log_spectrum({12, 20, 21});
  EXPECT_NEAR(spectral_distance(a, b, SpectralForm::weyl_l2),
              std::sqrt(std::pow(2.0 / 1, 2) + std::pow(9.0 / 3, 2)), 1e-4);
  EXPECT_EQ(spectral_distance(a, a, SpectralForm::weyl_l2), 0.0);
  // Unlike the logarithms, a difference counts by its size: the same ratio weighs more high up.
  EXPECT_LT(
      spectral_distance(log_spectrum({10, 1000}), log_spectrum({20, 1000}), SpectralForm::weyl_l2),
      spectral_distance(log_spectrum({10, 1000}), log_spectrum({10, 2000}), SpectralForm::weyl_l2));
}

TEST(FusedDistance, IsTheWeightedGeometricMean) {
  EXPECT_NEAR(fused_distance(0.5, 2.0, 0.5), 1.0, 1e-12);
  EXPECT_NEAR(fused_distance(0.2, 0.8, 0.95), std::pow(0.2, 0.05) * std::pow(0.8, 0.95), 1e-12);
  EXPECT_EQ(fused_distance(0.3, 0.7, 0.0), 0.3);
  EXPECT_EQ(fused_distance(0.3, 0.7, 1.0), 0.7);
  EXPECT_EQ(fused_distance(0.0, 0.7, 0.5), 0.0);  // identical charts: nothing closer
}

// Why no normalising constant is needed: multiplying every chart distance (or every spectral
// one) by the same factor multiplies every fused distance by one factor, so the order stays.
TEST(FusedDistance, RescalingEitherPartKeepsTheOrder) {
  const std::vector<std::pair<double, double>> parts = {
      {0.1, 3.0}, {0.5, 0.4}, {0.9, 0.2}, {0.3, 1.1}, {2.0, 0.05}};
  auto order = [&](double rcu_scale, double spectral_scale) {
    std::vector<int> o = {0, 1, 2, 3, 4};
    std::sort(o.begin(), o.end(), [&](int a, int b) {
      return fused_distance(rcu_scale * parts[a].first, spectral_scale * parts[a].second, 0.7) <
             fused_distance(rcu_scale * parts[b].first, spectral_scale * parts[b].second, 0.7);
    });
    return o;
  };
  EXPECT_EQ(order(1, 1), order(100, 1));
  EXPECT_EQ(order(1, 1), order(1, 0.001));
}

TEST(ModelMatcherMethods, EachMethodRanksByItsOwnPartsAndMatchesAlwaysComeWithBoth) {
  const ChartSet query = one_disk(1.0f, {10, 20, 30});
  const ChartSet model = one_disk(2.0f, {10, 25, 30});
  ModelDistanceOptions o;
  o.method = RankingMethod::rcu;
  const ModelDistance rcu = model_distance(query, model, o);
  o.method = RankingMethod::spectral;
  const ModelDistance spectral = model_distance(query, model, o);
  o.method = RankingMethod::fused;
  const ModelDistance fused = model_distance(query, model, o);
  EXPECT_GT(rcu.rcu, 0);
  EXPECT_NEAR(rcu.spectral, std::log(25.0 / 20.0), 1e-6);
  EXPECT_EQ(rcu.distance, rcu.rcu);
  EXPECT_EQ(spectral.distance, spectral.spectral);
  EXPECT_EQ(fused.distance, fused_distance(fused.rcu, fused.spectral, o.spectral_weight));
  for (const ModelDistance* d : {&rcu, &spectral, &fused}) {
    EXPECT_EQ(d->rcu, rcu.rcu);
    EXPECT_EQ(d->spectral, rcu.spectral);
    ASSERT_EQ(d->matches.size(), 1u);
  }
  // distance() agrees with distance_with_matches() for every method.
  for (RankingMethod m : {RankingMethod::rcu, RankingMethod::spectral, RankingMethod::fused}) {
    o.method = m;
    ModelMatcher matcher(o);
    EXPECT_EQ(matcher.distance(query, model), matcher.distance_with_matches(query, model).distance);
  }
}

// On real spectra: an icosphere's computed eigenvalues are near the sphere's closed form, 4 pi
// l(l+1) with multiplicity 2l+1 at unit area, in every form, and an ellipsoid's far from it.
TEST(SpectralDistance, EveryFormPutsAnIcosphereNearTheSphereAndAnEllipsoidFar) {
  constexpr int kCount = 20;  // l = 1 to 4, each 2l+1 times, but the last
  std::vector<double> closed_form;
  for (int l = 1; int(closed_form.size()) < kCount; ++l)
    for (int m = 0; m < 2 * l + 1 && int(closed_form.size()) < kCount; ++m)
      closed_form.push_back(4 * std::numbers::pi * l * (l + 1));
  const TriangleMesh sphere = shapes::icosphere(4);  // 2562 vertices
  const TriangleMesh ellipsoid =
      shapes::transformed(sphere, {1.6, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0}, 1.0);
  auto sphere_spectrum = laplace_beltrami_spectrum(sphere, kCount);
  auto ellipsoid_spectrum = laplace_beltrami_spectrum(ellipsoid, kCount);
  ASSERT_TRUE(sphere_spectrum && ellipsoid_spectrum);
  const auto exact = log_spectrum(closed_form);
  for (SpectralForm form : {SpectralForm::log_l2, SpectralForm::log_l1, SpectralForm::weyl_l2}) {
    const double near = spectral_distance(log_spectrum(*sphere_spectrum), exact, form);
    const double far = spectral_distance(log_spectrum(*ellipsoid_spectrum), exact, form);
    EXPECT_LT(near, 0.1 * far) << int(form);
  }
  // weyl's figure itself: the sphere's eigenvalues over their rank, doubled, are as far away as
  // they are long.
  double length = 0;
  for (int i = 0; i < kCount; ++i) length += std::pow(closed_form[i] / (i + 1), 2);
  std::vector<double> doubled = closed_form;
  for (double& e : doubled) e *= 2;
  EXPECT_NEAR(spectral_distance(exact, log_spectrum(doubled), SpectralForm::weyl_l2),
              std::sqrt(length), 1e-5 * std::sqrt(length));
}

// The matcher and the bound compare spectra in the collection's form.
TEST(ModelMatcherMethods, TheSpectralPartIsInTheOptionsForm) {
  const ChartSet query = one_disk(1.0f, {10, 20, 30});
  const ChartSet model = one_disk(2.0f, {10, 25, 30});
  ModelDistanceOptions o;
  o.method = RankingMethod::spectral;
  for (SpectralForm form : {SpectralForm::log_l2, SpectralForm::log_l1, SpectralForm::weyl_l2}) {
    o.spectral_form = form;
    const double expected = spectral_distance(query.log_spectrum, model.log_spectrum, form);
    EXPECT_EQ(model_distance(query, model, o).distance, expected);
    EXPECT_EQ(ModelMatcher(o).distance(query, model), expected);
    EXPECT_EQ(DistanceBound(o)(query, model), expected);
  }
  EXPECT_NEAR(spectral_distance(query.log_spectrum, model.log_spectrum, SpectralForm::weyl_l2),
              5.0 / 2, 1e-4);
}

// Collections made before the spectrum have none: fused ranks them by charts alone, spectral
// puts them last.
TEST(ModelMatcherMethods, WithoutSpectraFusedIsTheChartsAloneAndSpectralRanksLast) {
  const ChartSet query = one_disk(1.0f, {}), model = one_disk(2.0f, {});
  ModelDistanceOptions o;
  o.method = RankingMethod::fused;
  const ModelDistance fused = model_distance(query, model, o);
  EXPECT_EQ(fused.distance, fused.rcu);
  EXPECT_EQ(fused.spectral, kNone);
  o.method = RankingMethod::spectral;
  EXPECT_EQ(model_distance(query, model, o).distance, kNone);
}

// A model whose charts match the query's worse but whose spectrum is far closer is ranked first
// by the fused distance (weight 0.95) and second by the charts alone.
TEST(ModelMatcherMethods, FusedRankingFollowsTheSpectrumWhereTheChartsDisagree) {
  const ChartSet query = one_disk(1.0f, {10, 20, 30});
  const std::vector<ChartSet> models = {one_disk(1.2f, {15, 40, 60}), one_disk(1.5f, {10, 21, 30})};
  ModelDistanceOptions o;
  o.method = RankingMethod::rcu;
  EXPECT_EQ(rank_models(query, models, 2, o)[0].index, 0);
  o.method = RankingMethod::fused;
  const auto fused = rank_models(query, models, 2, o);
  EXPECT_EQ(fused[0].index, 1);
  EXPECT_GT(fused[0].rcu, fused[1].rcu);
  EXPECT_LT(fused[0].spectral, fused[1].spectral);
}

}  // namespace
}  // namespace reebdex
