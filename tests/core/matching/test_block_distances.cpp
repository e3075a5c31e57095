// The block bound's pair-cost kernel (core/matching/block_distances.h): on every Highway target
// this build has and the machine runs, each cost is bit for bit block_distance, for lists of any
// length (none, one, more than a vector's lanes, more than the kernel lays out at once) and block
// means of every sign and magnitude.
#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/matching/block_distances.h"
#include "support/highway_targets.h"

namespace reebdex {
namespace {

std::vector<ChartDescriptor> charts(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<float> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-20, 20);
  std::vector<ChartDescriptor> out(n);
  // Magnitudes far apart, so that any other order of the float sums would round differently.
  for (ChartDescriptor& c : out)
    for (float& x : c.blocks) x = std::ldexp(mantissa(rng), exponent(rng));
  return out;
}

TEST(BlockDistances, BitForBitTheReferenceOnEveryTarget) {
  std::mt19937 rng(11);
  on_every_highway_target([&](int64_t target) {
    for (std::size_t rows : {0u, 1u, 3u, 17u})
      for (std::size_t cols : {0u, 1u, 5u, 16u, 33u, 64u, 70u, 131u}) {
        const std::vector<ChartDescriptor> a = charts(rng, rows), b = charts(rng, cols);
        std::vector<double> out(rows * cols, -1);
        block_distances(a, b, out);
        for (std::size_t i = 0; i < rows; ++i)
          for (std::size_t j = 0; j < cols; ++j)
            ASSERT_EQ(out[i * cols + j], block_distance(a[i].blocks, b[j].blocks))
                << hwy::TargetName(target) << ", " << rows << " x " << cols << " at " << i << ", "
                << j;
      }
  });
}

TEST(BlockDistances, TheMeanOfTheBlocksDifferences) {
  SignatureBlocks a{}, b{};
  for (int k = 0; k < kSignatureBlocks; ++k) {
    a[std::size_t(k)] = float(k);
    b[std::size_t(k)] = float(2 * k) - 1;  // |a - b| = |1 - k|: 1 0 1 2 3 4 5 6, sum 22
  }
  EXPECT_EQ(block_distance(a, b), 22.0 / 8);
}

}  // namespace
}  // namespace reebdex
