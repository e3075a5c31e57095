#include "core/matching/piece_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace reebdex {
namespace {

// Where sample i of a piece falls among the whole's samples at one scale t: between samples
// `low` and low + 1 at `weight` of the way.
struct SampleLookup {
  std::array<int, kSignatureSamples> low{};
  std::array<float, kSignatureSamples> weight{};
};

std::array<SampleLookup, kPieceScales> make_lookups() {
  std::array<SampleLookup, kPieceScales> out{};
  for (int s = 0; s < kPieceScales; ++s) {
    const double t = std::exp2(double(s - (kPieceScales - 1)) / 4);  // 1/16 .. 1
    for (int i = 0; i < kSignatureSamples; ++i) {
      // Sample i is at rho = (i + 1) / 64, so rho t is at index (i + 1) t - 1, at most 63.
      const double at = (i + 1) * t - 1;
      if (at <= 0) {
        out[s].low[i] = 0;  // nearer the tip than the first sample: lambda is near 1 there
      } else {
        const int low = std::min(int(at), kSignatureSamples - 2);
        out[s].low[i] = low;
        out[s].weight[i] = float(at - low);
      }
    }
  }
  return out;
}

// Constant tables, made once: every pair of every ranking reads them, and they depend on nothing.
const std::array<SampleLookup, kPieceScales>& lookups() {
  static const std::array<SampleLookup, kPieceScales> tables = make_lookups();
  return tables;
}

}  // namespace

double piece_distance(const ChartDescriptor& piece, const ChartDescriptor& whole, double limit) {
  double best = limit;
  constexpr int kStretch = 16;  // samples summed between checks against the best so far
  for (const SampleLookup& lookup : lookups()) {
    // A scale is dropped once its partial sum exceeds the best whole one: sums only grow.
    const float stop = float(best * kSignatureSamples);
    float sum = 0;
    for (int start = 0; start < kSignatureSamples && sum <= stop; start += kStretch)
      for (int i = start; i < start + kStretch; ++i) {
        const int low = lookup.low[i];
        const float w = lookup.weight[i];
        const float value = whole.samples[low] * (1 - w) + whole.samples[low + 1] * w;
        sum += std::abs(piece.samples[i] - value);
      }
    if (sum <= stop) best = std::min(best, double(sum) / kSignatureSamples);
  }
  return best;
}

}  // namespace reebdex
