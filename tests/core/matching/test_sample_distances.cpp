// The chart-cost kernel (core/matching/sample_distances.h): on every Highway target this build
// has and the machine runs, each cost is bit for bit mean_absolute_difference, for lists of any
// length (none, one, more than a vector's lanes) and samples of every sign and magnitude.
#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/matching/sample_distances.h"
#include "support/highway_targets.h"

namespace reebdex {
namespace {

std::vector<ChartDescriptor> charts(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<float> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-20, 20);
  std::vector<ChartDescriptor> out(n);
  // Magnitudes far apart, so that any other order of the float sums would round differently.
  for (ChartDescriptor& c : out) {
    Signature values;
    for (float& x : values) x = std::ldexp(mantissa(rng), exponent(rng));
    c.samples = ChartSamples(values);
  }
  return out;
}

TEST(SampleDistances, BitForBitTheReferenceOnEveryTarget) {
  std::mt19937 rng(5);
  on_every_highway_target([&](int64_t target) {
    for (std::size_t rows : {0u, 1u, 3u, 17u})
      for (std::size_t cols : {0u, 1u, 5u, 16u, 33u}) {
        const std::vector<ChartDescriptor> a = charts(rng, rows), b = charts(rng, cols);
        std::vector<double> out(rows * cols, -1);
        sample_distances(a, b, out);
        for (std::size_t i = 0; i < rows; ++i)
          for (std::size_t j = 0; j < cols; ++j)
            ASSERT_EQ(out[i * cols + j], mean_absolute_difference(a[i].samples, b[j].samples))
                << hwy::TargetName(target) << ", " << rows << " x " << cols;
      }
  });
}

}  // namespace
}  // namespace reebdex
