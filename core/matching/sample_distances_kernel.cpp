// sample_distances on Highway's vectors, compiled for each x86 target and chosen at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/matching/sample_distances_kernel.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
// The include order matters: foreach_target first, then highway.
#include <hwy/highway.h>

#include "core/matching/sample_distances.h"

HWY_BEFORE_NAMESPACE();
namespace reebdex {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

constexpr int kParts = 16;  // the partial sums of mean_absolute_difference

void SampleDistances(const ChartDescriptor* a, std::size_t rows, const ChartDescriptor* b,
                     std::size_t cols, double* out) {
  const hn::ScalableTag<float> d;
  constexpr std::size_t kMaxVectors = kParts;  // 16 lanes of one float each, at the narrowest
  const std::size_t lanes = hn::Lanes(d), vectors = kParts / lanes;
  HWY_ALIGN float part[kParts];
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j) {
      const ChartSamples& x = a[i].samples;
      const ChartSamples& y = b[j].samples;
      // least + step * steps, as ChartSamples decodes it (the product is exact, so a fused
      // multiply-add rounds as the separate ones do).
      const auto load = [&](const ChartSamples& c, std::size_t at) {
        const auto steps =
            hn::PromoteTo(hn::Rebind<std::int32_t, decltype(d)>(),
                          hn::LoadU(hn::Rebind<std::uint16_t, decltype(d)>(), c.steps() + at));
        return hn::MulAdd(hn::Set(d, c.step()), hn::ConvertTo(d, steps), hn::Set(d, c.least()));
      };
      hn::Vec<decltype(d)> sum[kMaxVectors];
      // Lane l of vector v holds partial sum v * lanes + l: samples k = that, + 16, + 32, + 48.
      for (std::size_t v = 0; v < vectors; ++v) {
        sum[v] = hn::Abs(hn::Sub(load(x, v * lanes), load(y, v * lanes)));
        for (std::size_t k = kParts; k < std::size_t(kSignatureSamples); k += kParts)
          sum[v] =
              hn::Add(sum[v], hn::Abs(hn::Sub(load(x, k + v * lanes), load(y, k + v * lanes))));
      }
      // The tree, as far as it runs between whole vectors; the rest lane by lane.
      std::size_t count = vectors;
      for (; count > 1; count /= 2)
        for (std::size_t v = 0; v < count / 2; ++v) sum[v] = hn::Add(sum[v], sum[v + count / 2]);
      hn::Store(sum[0], d, part);
      for (std::size_t width = lanes / 2; width > 0; width /= 2)
        for (std::size_t l = 0; l < width; ++l) part[l] += part[l + width];
      out[i * cols + j] = double(part[0]) / kSignatureSamples;
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace reebdex
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace reebdex {

HWY_EXPORT(SampleDistances);

void sample_distances(std::span<const ChartDescriptor> a, std::span<const ChartDescriptor> b,
                      std::span<double> out) {
  HWY_DYNAMIC_DISPATCH(SampleDistances)(a.data(), a.size(), b.data(), b.size(), out.data());
}

}  // namespace reebdex
#endif
