// The rigid term's distance kernel (panoramic_distance, core/signatures/panoramic_views.h): the
// same bits on every Highway target this build has and the machine runs, for cylinders of every
// length (shorter than the 16 partial sums, a multiple of them, with a remainder); the best of
// the six pairings of cylinders; infinite for descriptors that cannot be compared.
#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/signatures/panoramic_views.h"
#include "support/highway_targets.h"

namespace reebdex {
namespace {

std::vector<float> descriptor(std::mt19937& rng, std::size_t size) {
  std::uniform_real_distribution<float> mantissa(0, 1);
  std::uniform_int_distribution<int> exponent(-20, 0);
  std::vector<float> out(size);
  // Magnitudes far apart, so that any other order of the float sums would round differently.
  for (float& x : out) x = std::ldexp(mantissa(rng), exponent(rng));
  return out;
}

TEST(PanoramicDistance, TheSameBitsOnEveryTarget) {
  std::mt19937 rng(3);
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  for (std::size_t block : {1u, 5u, 16u, 32u, 162u, 170u}) {
    for (int trial = 0; trial < 20; ++trial) {
      const std::vector<float> a = descriptor(rng, 3 * block), b = descriptor(rng, 3 * block);
      hwy::SetSupportedTargetsForTest(targets.back());
      const double reference = panoramic_distance(a, b);
      on_every_highway_target([&](int64_t target) {
        ASSERT_EQ(panoramic_distance(a, b), reference)
            << hwy::TargetName(target) << ", cylinders of " << block;
      });
    }
  }
}

TEST(PanoramicDistance, TheBestPairingOfCylinders) {
  // a's cylinders are 0, 1, 2 everywhere, b's 2, 0, 1: paired as b's 1, 2, 0 they are equal.
  const std::size_t block = 37;
  std::vector<float> a(3 * block), b(3 * block);
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t k = 0; k < block; ++k) {
      a[c * block + k] = float(c);
      b[c * block + k] = float((c + 2) % 3);
    }
  EXPECT_EQ(panoramic_distance(a, b), 0.0);
  // Shifted by one half everywhere: every value differs by 0.5 in the best pairing.
  for (float& x : b) x += 0.5f;
  EXPECT_EQ(panoramic_distance(a, b), 0.5 * 3 * block);
}

TEST(PanoramicDistance, InfiniteForDescriptorsThatCannotBeCompared) {
  const std::vector<float> three(3, 1.0f), six(6, 1.0f), four(4, 1.0f);
  EXPECT_EQ(panoramic_distance(three, six), std::numeric_limits<double>::infinity());
  EXPECT_EQ(panoramic_distance(four, four), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace reebdex
