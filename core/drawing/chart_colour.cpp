#include "core/drawing/chart_colour.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace reebdex {

std::array<int, 3> chart_colour(int chart) {
  const double hue = std::fmod(chart * 0.618033988749895, 1.0) * 6;
  const double s = 0.65, v = 0.9;
  const int sector = int(hue);
  const double frac = hue - sector;
  const double p = v * (1 - s), q = v * (1 - s * frac), t = v * (1 - s * (1 - frac));
  const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  const auto& c = rgb[sector % 6];
  return {int(c[0] * 255), int(c[1] * 255), int(c[2] * 255)};
}

std::string hex_colour(std::array<int, 3> rgb, double shade) {
  char buffer[8];
  auto channel = [&](int c) { return std::clamp(int(std::lround(c * shade)), 0, 255); };
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", channel(rgb[0]), channel(rgb[1]),
                channel(rgb[2]));
  return buffer;
}

}  // namespace reebdex
