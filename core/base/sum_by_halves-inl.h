// The lanes of a Highway vector added in a fixed tree: the upper half onto the lower, until one
// lane is left. With the partial sums of a reduction laid out across lanes, every target then adds
// them in the same order (lane l and l + 8 of 16, then l + 4, l + 2, l + 1), so that a distance's
// bits do not depend on the machine. Included once per target, inside a kernel's
// foreach_target pass (Highway's -inl.h convention).
#if defined(REEBDEX_CORE_BASE_SUM_BY_HALVES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef REEBDEX_CORE_BASE_SUM_BY_HALVES_INL_H_
#undef REEBDEX_CORE_BASE_SUM_BY_HALVES_INL_H_
#else
#define REEBDEX_CORE_BASE_SUM_BY_HALVES_INL_H_
#endif

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace reebdex {
namespace HWY_NAMESPACE {

template <class D>
HWY_INLINE float SumByHalves([[maybe_unused]] D d, hwy::HWY_NAMESPACE::Vec<D> v) {
  namespace hn = hwy::HWY_NAMESPACE;
#if HWY_TARGET == HWY_SCALAR  // one lane, and no halves
  return hn::GetLane(v);
#else
  if constexpr (hn::MaxLanes(d) == 1) {
    return hn::GetLane(v);
  } else {
    const hn::Half<D> half;
    return SumByHalves(half, hn::Add(hn::LowerHalf(half, v), hn::UpperHalf(half, v)));
  }
#endif
}

}  // namespace HWY_NAMESPACE
}  // namespace reebdex
HWY_AFTER_NAMESPACE();

#endif
