// The block distances of RigidPivots::distances on Highway's vectors, compiled for each x86
// target and chosen at run time: a load computes them for every model and pivot (32 million at
// a million models), Eigen's sums at Debian's baseline (SSE2) took seconds of the start.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/matching/rigid_pivots_kernel.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
// The include order matters: foreach_target first, then highway.
#include <hwy/highway.h>

#include "core/matching/rigid_pivots.h"

HWY_BEFORE_NAMESPACE();
namespace reebdex {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// out[9 p + 3 a + b]: the L1 distance of cylinder a of `views` to cylinder b of pivot p, each
// cylinder `block` floats, the pivots one after the other in `pivots`.
void CylinderDistances(const float* views, const float* pivots, std::size_t count,
                       std::size_t block, float* out) {
  const hn::ScalableTag<float> d;
  const std::size_t lanes = hn::Lanes(d), whole = block - block % lanes;
  for (std::size_t p = 0; p < count; ++p)
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = 0; b < 3; ++b) {
        const float* x = views + a * block;
        const float* y = pivots + (3 * p + b) * block;
        auto sum = hn::Zero(d);
        for (std::size_t i = 0; i < whole; i += lanes)
          sum = hn::Add(sum, hn::Abs(hn::Sub(hn::LoadU(d, x + i), hn::LoadU(d, y + i))));
        float total = hn::GetLane(hn::SumOfLanes(d, sum));
        for (std::size_t i = whole; i < block; ++i) total += std::abs(x[i] - y[i]);
        out[9 * p + 3 * a + b] = total;
      }
}

}  // namespace HWY_NAMESPACE
}  // namespace reebdex
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace reebdex {

HWY_EXPORT(CylinderDistances);

void pivot_cylinder_distances(const float* views, const float* pivots, std::size_t count,
                              std::size_t block, float* out) {
  HWY_DYNAMIC_DISPATCH(CylinderDistances)(views, pivots, count, block, out);
}

}  // namespace reebdex
#endif
