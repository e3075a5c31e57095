// A chart's samples in 16-bit steps (core/matching/chart_samples.h): each kept to within half a
// step, the step the least power of two that spans the chart's range in 65,535 steps; constant
// samples exactly; NaN, infinities and huge values clamped so that the range stays finite.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/matching/chart_samples.h"

namespace reebdex {
namespace {

Signature uniform(std::mt19937& rng, float low, float high) {
  std::uniform_real_distribution<float> value(low, high);
  Signature s;
  for (float& x : s) x = value(rng);
  return s;
}

TEST(ChartSamples, EachWithinHalfAStepOfTheLeastPowerOfTwoSpanningTheRange) {
  std::mt19937 rng(3);
  for (auto [low, high] :
       {std::pair{-6.9f, 0.2f}, {-1e-3f, 1e-3f}, {0.0f, 3e4f}, {1e5f, 1e5f + 1}}) {
    const Signature values = uniform(rng, low, high);
    const ChartSamples kept(values);
    const float least = *std::min_element(values.begin(), values.end());
    const float most = *std::max_element(values.begin(), values.end());
    EXPECT_EQ(kept.least(), least);
    int exponent = 0;
    EXPECT_EQ(std::frexp(kept.step(), &exponent), 0.5f) << "a power of two";
    EXPECT_GE(double(kept.least()) + 65535.0 * kept.step(), double(most));
    EXPECT_LT(double(kept.least()) + 65535.0 * kept.step() / 2, double(most)) << "the least such";
    for (int k = 0; k < kSignatureSamples; ++k) {
      // Half a step, and the one rounding of least + step * steps.
      const double allowed = kept.step() / 2 + std::abs(values[std::size_t(k)]) * 6e-8;
      EXPECT_NEAR(kept[k], values[std::size_t(k)], allowed) << k;
      EXPECT_EQ(kept.values()[std::size_t(k)], kept[k]);
    }
  }
  // A log-scale chart spanning 7 units is kept to 5e-5 (a half float would keep 0.002).
  const ChartSamples log_chart(uniform(rng, -6.9f, 0.1f));
  EXPECT_LE(log_chart.step() / 2, 6.2e-5f);
}

TEST(ChartSamples, ConstantSamplesAreExact) {
  Signature same;
  same.fill(2.7f);
  const ChartSamples kept(same);
  EXPECT_EQ(kept.step(), 0);
  for (int k = 0; k < kSignatureSamples; ++k) EXPECT_EQ(kept[k], 2.7f);
}

TEST(ChartSamples, NanInfinitiesAndHugeValuesAreClampedToAFiniteRange) {
  Signature odd;
  odd.fill(1.0f);
  odd[0] = std::numeric_limits<float>::quiet_NaN();
  odd[1] = -std::numeric_limits<float>::infinity();
  odd[2] = 1e38f;
  const ChartSamples kept(odd);
  EXPECT_NEAR(kept[0], kSampleFar, kept.step());
  EXPECT_EQ(kept[1], -kSampleFar);  // the least, kept exactly
  for (int k = 0; k < kSignatureSamples; ++k) EXPECT_TRUE(std::isfinite(kept[k])) << k;
  EXPECT_NEAR(kept[5], 1.0f, kept.step());
}

}  // namespace
}  // namespace reebdex
