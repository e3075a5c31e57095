#include "core/matching/chart_samples.h"

#include <algorithm>
#include <cmath>

namespace reebdex {

ChartSamples::ChartSamples(const Signature& values) {
  Signature v;
  for (std::size_t k = 0; k < v.size(); ++k)
    v[k] = std::isnan(values[k]) ? kSampleFar : std::clamp(values[k], -kSampleFar, kSampleFar);
  // Plain values, not a structured binding: clang (the fuzz build) cannot capture one.
  const auto extremes = std::minmax_element(v.begin(), v.end());
  least_ = *extremes.first;
  const double most = *extremes.second;
  const double range = most - double(least_);
  // The least power of two whose 65,535 steps reach the largest sample (from least_, in float).
  int exponent = range > 0 ? std::ilogb(range / 65535) : 0;
  const auto reaches = [&](int e) { return double(least_) + std::ldexp(65535.0, e) >= most; };
  while (range > 0 && !reaches(exponent)) ++exponent;
  while (range > 0 && reaches(exponent - 1)) --exponent;
  step_ = range > 0 ? std::ldexp(1.0f, exponent) : 0.0f;
  // Times the step's inverse (a power of two too: exact), rounded to nearest: a load decodes
  // millions of charts through here.
  const double per_step = range > 0 ? 1.0 / double(step_) : 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double steps = std::nearbyint((double(v[k]) - least_) * per_step);
    steps_[k] = std::uint16_t(std::clamp(steps, 0.0, 65535.0));
  }
}

Signature ChartSamples::values() const {
  Signature out;
  for (int k = 0; k < kSignatureSamples; ++k) out[std::size_t(k)] = (*this)[k];
  return out;
}

}  // namespace reebdex
