// Percentiles of measured latencies, for the HTTP benchmarks.
#pragma once

#include <algorithm>
#include <vector>

namespace reebdex {

// The value at fraction p (0..1) of the sorted values, nearest rank; 0 for none.
inline double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, std::size_t(p * double(values.size() - 1) + 0.5))];
}

}  // namespace reebdex
