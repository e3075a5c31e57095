// panoramic_distance on Highway's vectors, compiled for each x86 target and chosen at run time:
// ranking calls it for every model its summary cannot exclude (Eigen's sums at Debian's
// baseline, SSE2, took three times as long on AVX-512). Sixteen partial sums, each over every
// sixteenth value of a cylinder, added by halves of a vector, then the last values in order: the
// same bits on every target.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/signatures/panoramic_distance_kernel.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
// The include order matters: foreach_target first, then highway.
#include <hwy/highway.h>

#include "core/base/sum_by_halves-inl.h"
#include "core/signatures/panoramic_views.h"

HWY_BEFORE_NAMESPACE();
namespace reebdex {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

constexpr std::size_t kParts = 16;

// Sum of |x - y| over `size` floats.
float CylinderDistance(const float* HWY_RESTRICT x, const float* HWY_RESTRICT y, std::size_t size) {
  const hn::ScalableTag<float> d;
  constexpr std::size_t kMaxVectors = kParts;  // 16 vectors of one lane, at the narrowest
  const std::size_t lanes = hn::Lanes(d), vectors = kParts / lanes;
  const std::size_t whole = size - size % kParts;
  // Lane l of vector v holds partial sum v * lanes + l: values k = that, + 16, + 32, ...
  hn::Vec<decltype(d)> sum[kMaxVectors];
  for (std::size_t v = 0; v < vectors; ++v) sum[v] = hn::Zero(d);
  for (std::size_t k = 0; k < whole; k += kParts)
    for (std::size_t v = 0; v < vectors; ++v)
      sum[v] = hn::Add(sum[v], hn::Abs(hn::Sub(hn::LoadU(d, x + k + v * lanes),
                                               hn::LoadU(d, y + k + v * lanes))));
  for (std::size_t count = vectors; count > 1; count /= 2)
    for (std::size_t v = 0; v < count / 2; ++v) sum[v] = hn::Add(sum[v], sum[v + count / 2]);
  float total = SumByHalves(d, sum[0]);
  for (std::size_t k = whole; k < size; ++k) total += std::abs(x[k] - y[k]);
  return total;
}

double PanoramicDistance(const float* a, const float* b, std::size_t size) {
  // Which principal axis is which is a guess when two variances are close (a square table, a
  // cylinder): every cylinder of one is compared with every cylinder of the other, and the
  // distance is the best of the six ways to pair them (9 block distances, not 6 full ones).
  const std::size_t block = size / 3;
  double cylinder[3][3];
  for (std::size_t p = 0; p < 3; ++p)
    for (std::size_t q = 0; q < 3; ++q)
      cylinder[p][q] = CylinderDistance(a + p * block, b + q * block, block);
  std::array<int, 3> pairing = {0, 1, 2};
  double best = std::numeric_limits<double>::infinity();
  do {
    best =
        std::min(best, cylinder[0][pairing[0]] + cylinder[1][pairing[1]] + cylinder[2][pairing[2]]);
  } while (std::next_permutation(pairing.begin(), pairing.end()));
  return best;
}

}  // namespace HWY_NAMESPACE
}  // namespace reebdex
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace reebdex {

HWY_EXPORT(PanoramicDistance);

double panoramic_distance(std::span<const float> a, std::span<const float> b) {
  if (a.size() != b.size() || a.size() % 3 != 0) return std::numeric_limits<double>::infinity();
  return HWY_DYNAMIC_DISPATCH(PanoramicDistance)(a.data(), b.data(), a.size());
}

}  // namespace reebdex
#endif
