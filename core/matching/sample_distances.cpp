#include "core/matching/sample_distances.h"

#include <cmath>

namespace reebdex {

// Mean absolute difference of the 64 samples: the innermost loop of ranking. Sixteen partial
// sums, each over every sixteenth sample, then added in a fixed tree: the compiler vectorises it
// (a single float sum is a chain it may not reorder: 4 times slower), and every target adds the
// same numbers in the same order, so a distance is the same on every machine.
double mean_absolute_difference(const ChartSamples& half_a, const ChartSamples& half_b) {
  const Signature a = half_a.values(), b = half_b.values();
  constexpr int kParts = 16;
  static_assert(kSignatureSamples % kParts == 0);
  float part[kParts] = {};
  for (int k = 0; k < kSignatureSamples; k += kParts)
    for (int l = 0; l < kParts; ++l) part[l] += std::abs(a[k + l] - b[k + l]);
  for (int width = kParts / 2; width > 0; width /= 2)
    for (int l = 0; l < width; ++l) part[l] += part[l + width];
  return double(part[0]) / kSignatureSamples;
}

}  // namespace reebdex
