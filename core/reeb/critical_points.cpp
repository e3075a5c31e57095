#include "core/reeb/critical_points.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace reebdex {

const char* critical_kind_name(CriticalKind kind) {
  switch (kind) {
    case CriticalKind::minimum:
      return "minimum";
    case CriticalKind::maximum:
      return "maximum";
    case CriticalKind::saddle:
      return "saddle";
  }
  return "saddle";
}

std::vector<double> strictly_ordered(std::span<const double> f) {
  std::vector<int> order(f.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return f[a] < f[b] || (f[a] == f[b] && a < b); });
  double range = 0;
  for (double v : f) range = std::max(range, std::abs(v));
  const double step = std::max(range, 1e-300) * 1e-13;
  std::vector<double> out(f.begin(), f.end());
  for (std::size_t k = 1; k < order.size(); ++k) {
    const double previous = out[order[k - 1]];
    if (out[order[k]] <= previous)
      out[order[k]] = std::max(previous + step, std::nextafter(previous, INFINITY));
  }
  return out;
}

std::vector<CriticalPoint> critical_points(const MeshConnectivity& connectivity,
                                           std::span<const double> f) {
  std::vector<CriticalPoint> out;
  for (int v = 0; v < static_cast<int>(f.size()); ++v) {
    const auto ring = connectivity.ring(v);
    const int n = static_cast<int>(ring.size());
    int lower = 0, changes = 0;
    for (int i = 0; i < n; ++i) {
      const bool below = f[ring[i]] < f[v];
      lower += below;
      changes += below != (f[ring[(i + 1) % n]] < f[v]);
    }
    if (lower == n) {
      out.push_back({v, CriticalKind::maximum, 1});
    } else if (lower == 0) {
      out.push_back({v, CriticalKind::minimum, 1});
    } else if (changes > 2) {
      out.push_back({v, CriticalKind::saddle, changes / 2 - 1});
    }
  }
  std::sort(out.begin(), out.end(), [&](const CriticalPoint& a, const CriticalPoint& b) {
    return f[a.vertex] < f[b.vertex];
  });
  return out;
}

}  // namespace reebdex
