// The rigid term's distance: Euclidean between descriptors of the same options, and the one
// "no distance" value when either is missing or they were made with other options.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/matching/spherical_harmonic_distance.h"

namespace reebdex {
namespace {

TEST(SphericalHarmonicDistance, IsEuclidean) {
  std::vector<float> a(544, 0.0f), b(544, 0.0f);
  EXPECT_EQ(spherical_harmonic_distance(a, b), 0);
  a[0] = 3, b[543] = 4;  // the first and the last value both count
  EXPECT_DOUBLE_EQ(spherical_harmonic_distance(a, b), 5);
  EXPECT_DOUBLE_EQ(spherical_harmonic_distance(b, a), 5);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = float(i % 7) * 0.25f, b[i] = 1;
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (double(a[i]) - 1) * (double(a[i]) - 1);
  EXPECT_NEAR(spherical_harmonic_distance(a, b), std::sqrt(sum), 1e-5 * std::sqrt(sum));
}

TEST(SphericalHarmonicDistance, NoneWhenMissingOrOfOtherOptions) {
  const std::vector<float> a(512, 1.0f), shorter(288, 1.0f), none;
  EXPECT_EQ(spherical_harmonic_distance(a, none), kNoSphericalHarmonicDistance);
  EXPECT_EQ(spherical_harmonic_distance(none, a), kNoSphericalHarmonicDistance);
  EXPECT_EQ(spherical_harmonic_distance(none, none), kNoSphericalHarmonicDistance);
  EXPECT_EQ(spherical_harmonic_distance(a, shorter), kNoSphericalHarmonicDistance);
}

}  // namespace
}  // namespace reebdex
