// sample_distances on Highway's vectors, compiled for each x86 target and chosen at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/matching/sample_distances_kernel.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
// The include order matters: foreach_target first, then highway.
#include <hwy/highway.h>

#include "core/base/sum_by_halves-inl.h"
#include "core/matching/sample_distances.h"

HWY_BEFORE_NAMESPACE();
namespace reebdex {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

constexpr int kParts = 16;  // the partial sums of mean_absolute_difference

// The samples of `c` as floats into `to` (64, aligned): least + step * steps, as ChartSamples
// decodes them (the product is exact, so a fused multiply-add rounds as the separate ones do).
void Decode(const ChartSamples& c, float* HWY_RESTRICT to) {
  const hn::ScalableTag<float> d;
  const hn::Rebind<std::int32_t, decltype(d)> di;
  const hn::Rebind<std::uint16_t, decltype(d)> du16;
  const auto step = hn::Set(d, c.step()), least = hn::Set(d, c.least());
  for (std::size_t k = 0; k < std::size_t(kSignatureSamples); k += hn::Lanes(d))
    hn::Store(hn::MulAdd(step, hn::ConvertTo(d, hn::PromoteTo(di, hn::LoadU(du16, c.steps() + k))),
                         least),
              d, to + k);
}

// Models' chart lists are short: their samples are decoded once each into a buffer of this many
// charts (more are decoded pair by pair).
constexpr std::size_t kDecodedColumns = 64;

void SampleDistances(const ChartDescriptor* a, std::size_t rows, const ChartDescriptor* b,
                     std::size_t cols, double* out) {
  const hn::ScalableTag<float> d;
  constexpr std::size_t kMaxVectors = kParts;  // 16 lanes of one float each, at the narrowest
  const std::size_t lanes = hn::Lanes(d), vectors = kParts / lanes;
  HWY_ALIGN float row[kSignatureSamples], column[kSignatureSamples];
  HWY_ALIGN float columns[kDecodedColumns * kSignatureSamples];
  const bool decoded = cols <= kDecodedColumns;
  if (decoded)
    for (std::size_t j = 0; j < cols; ++j) Decode(b[j].samples, columns + j * kSignatureSamples);
  for (std::size_t i = 0; i < rows; ++i) {
    Decode(a[i].samples, row);
    for (std::size_t j = 0; j < cols; ++j) {
      const float* x = row;
      const float* y = columns + j * kSignatureSamples;
      if (!decoded) {
        Decode(b[j].samples, column);
        y = column;
      }
      hn::Vec<decltype(d)> sum[kMaxVectors];
      // Lane l of vector v holds partial sum v * lanes + l: samples k = that, + 16, + 32, + 48.
      for (std::size_t v = 0; v < vectors; ++v) {
        sum[v] = hn::Abs(hn::Sub(hn::Load(d, x + v * lanes), hn::Load(d, y + v * lanes)));
        for (int k = kParts; k < kSignatureSamples; k += kParts)
          sum[v] = hn::Add(sum[v], hn::Abs(hn::Sub(hn::Load(d, x + k + v * lanes),
                                                   hn::Load(d, y + k + v * lanes))));
      }
      // The tree, as far as it runs between whole vectors; the rest by halves of a vector.
      std::size_t count = vectors;
      for (; count > 1; count /= 2)
        for (std::size_t v = 0; v < count / 2; ++v) sum[v] = hn::Add(sum[v], sum[v + count / 2]);
      out[i * cols + j] = double(SumByHalves(d, sum[0])) / kSignatureSamples;
    }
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
