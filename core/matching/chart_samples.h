// A chart's 64 samples as ranking keeps them: 16-bit steps above the chart's least sample, the
// step a power of two, so that a resident model's charts take 120 bytes a chart less (of 312).
// A sample is kept to within half a step, under (largest - least) / 65,535: 6e-5 for a
// log-scale chart spanning 7 units, where a half float would have kept 0.002. Every distance,
// bound and mean is computed from the values kept, the query's as the models' (both are built by
// chart_descriptor), so the pruned ranking stays the exhaustive one exactly (docs/matching.md,
// What a shape is for matching).
#pragma once

#include <array>
#include <cstdint>

#include "core/signatures/stretching_signature.h"

namespace reebdex {

class ChartSamples {
 public:
  ChartSamples() = default;
  // Each value to the nearest step. Values are first clamped to +-kSampleFar, NaN taken as
  // kSampleFar (no stored model has one: the load refuses it), so that the range is finite.
  explicit ChartSamples(const Signature& values);

  // least() + step() * steps()[k], exactly as the chart-cost kernel decodes it: the product is
  // exact (a power of two times at most 65,535), the sum rounded once.
  float operator[](int k) const { return least_ + step_ * float(steps_[std::size_t(k)]); }
  Signature values() const;
  float least() const { return least_; }
  float step() const { return step_; }
  const std::uint16_t* steps() const { return steps_.data(); }
  bool operator==(const ChartSamples&) const = default;

 private:
  float least_ = 0, step_ = 0;
  std::array<std::uint16_t, kSignatureSamples> steps_{};
};

constexpr float kSampleFar = 1e30f;

}  // namespace reebdex
