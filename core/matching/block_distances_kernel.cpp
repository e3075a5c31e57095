// block_distances on Highway's vectors, compiled for each x86 target and chosen at run time.
#include <algorithm>
#include <cmath>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/matching/block_distances_kernel.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
// The include order matters: foreach_target first, then highway.
#include <hwy/highway.h>

#include "core/matching/block_distances.h"

HWY_BEFORE_NAMESPACE();
namespace reebdex {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The second list's blocks are laid out block by block for this many charts at a time.
constexpr std::size_t kColumns = 64;

void BlockDistances(const ChartDescriptor* a, std::size_t rows, const ChartDescriptor* b,
                    std::size_t cols, double* out) {
  const hn::ScalableTag<float> d;
  const std::size_t lanes = hn::Lanes(d);
  HWY_ALIGN float columns[kSignatureBlocks][kColumns];
  HWY_ALIGN float sums[kColumns];
  for (std::size_t first = 0; first < cols; first += kColumns) {
    const std::size_t count = std::min(kColumns, cols - first);
    const std::size_t padded = (count + lanes - 1) / lanes * lanes;
    for (int k = 0; k < kSignatureBlocks; ++k) {
      for (std::size_t j = 0; j < count; ++j) columns[k][j] = b[first + j].blocks[k];
      for (std::size_t j = count; j < padded; ++j) columns[k][j] = 0;
    }
    for (std::size_t i = 0; i < rows; ++i) {
      for (std::size_t j = 0; j < padded; j += lanes) {
        hn::Vec<decltype(d)> part[kSignatureBlocks];
        for (int k = 0; k < kSignatureBlocks; ++k)
          part[k] = hn::Abs(hn::Sub(hn::Set(d, a[i].blocks[k]), hn::Load(d, columns[k] + j)));
        // The reference's tree: 4 apart, then 2, then 1.
        for (int width = kSignatureBlocks / 2; width > 0; width /= 2)
          for (int k = 0; k < width; ++k) part[k] = hn::Add(part[k], part[k + width]);
        hn::Store(part[0], d, sums + j);
      }
      for (std::size_t j = 0; j < count; ++j)
        out[i * cols + first + j] = double(sums[j]) / kSignatureBlocks;
    }
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace reebdex
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace reebdex {

HWY_EXPORT(BlockDistances);

double block_distance(const SignatureBlocks& a, const SignatureBlocks& b) {
  float part[kSignatureBlocks];
  for (int k = 0; k < kSignatureBlocks; ++k) part[k] = std::abs(a[k] - b[k]);
  for (int width = kSignatureBlocks / 2; width > 0; width /= 2)
    for (int k = 0; k < width; ++k) part[k] += part[k + width];
  return double(part[0]) / kSignatureBlocks;
}

void block_distances(std::span<const ChartDescriptor> a, std::span<const ChartDescriptor> b,
                     std::span<double> out) {
  HWY_DYNAMIC_DISPATCH(BlockDistances)(a.data(), a.size(), b.data(), b.size(), out.data());
}

}  // namespace reebdex
#endif
