#include "core/signatures/stretching_signature.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/signatures/level_set_area.h"

namespace reebdex {

const char* chart_type_name(ChartType type) {
  return type == ChartType::disk ? "disk" : "annulus";
}

namespace {

constexpr int kBins = kSignatureSamples + 1;  // index k holds the area at rho_k = k / 64

// Accumulates a chart's cumulative area A(rho_k) from triangle pieces: pieces entirely below a
// sample add their whole area once (difference array), pieces straddling it add their part.
struct AreaAccumulator {
  std::array<double, kBins> whole{};
  std::array<double, kBins> partial{};

  // Piece of a triangle whose vertex rho-values are r (any order), area `area`, restricted to
  // rho in [lo, hi].
  void add(std::array<double, 3> r, double area, double lo, double hi) {
    std::sort(r.begin(), r.end());
    auto below = [&](double x) { return area_below(r[0], r[1], r[2], area, x); };
    const double base = below(lo), piece_area = below(hi) - base;
    if (piece_area <= 0) return;
    // In double first: rho can be huge for pieces far outside the chart's span.
    int k = int(std::clamp(std::floor(lo * kSignatureSamples), 1.0, double(kBins)));
    for (; k < kBins && double(k) / kSignatureSamples < hi; ++k)
      if (double(k) / kSignatureSamples > lo)
        partial[k] += below(double(k) / kSignatureSamples) - base;
    if (k < kBins) whole[k] += piece_area;
  }

  Signature signature(double length_scale, ChartType type) const {
    Signature out{};
    double cumulative = 0;
    for (int k = 1; k < kBins; ++k) {
      cumulative += whole[k];
      const double rho = double(k) / kSignatureSamples;
      const double canonical = type == ChartType::disk
                                   ? std::numbers::pi * rho * rho
                                   : std::numbers::pi * ((rho + 1) * (rho + 1) - 1);
      out[k - 1] = float((cumulative + partial[k]) / (length_scale * length_scale) / canonical);
    }
    return out;
  }
};

double length_scale(const ChartFrame& frame) {
  return frame.length_scale > 0 ? frame.length_scale : std::abs(frame.f_end - frame.f_origin);
}

double rho_of(double value, const ChartFrame& frame) {
  return (value - frame.f_origin) / (frame.f_end - frame.f_origin);
}

}  // namespace

std::vector<Signature> stretching_signatures(const TriangleMesh& mesh, std::span<const double> f,
                                             const ChartPartition& partition,
                                             std::span<const ChartFrame> frames) {
  std::vector<AreaAccumulator> acc(partition.charts.size());
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    const double area =
        triangle_area(mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]);
    const double low = std::min({f[tri[0]], f[tri[1]], f[tri[2]]});
    const double high = std::max({f[tri[0]], f[tri[1]], f[tri[2]]});
    for (int k = 0; k < partition.piece_count(t); ++k) {
      const int chart = partition.piece_chart[partition.piece_offsets[t] + k];
      const ChartFrame& frame = frames[chart];
      const double a = rho_of(partition.piece_low(t, k, low), frame);
      const double b = rho_of(partition.piece_high(t, k, high), frame);
      acc[chart].add({rho_of(f[tri[0]], frame), rho_of(f[tri[1]], frame), rho_of(f[tri[2]], frame)},
                     area, std::min(a, b), std::max(a, b));
    }
  }
  std::vector<Signature> out;
  out.reserve(acc.size());
  for (std::size_t c = 0; c < acc.size(); ++c)
    out.push_back(acc[c].signature(length_scale(frames[c]), frames[c].type));
  return out;
}

Signature stretching_signature(const TriangleMesh& mesh, std::span<const double> f,
                               const ChartFrame& frame) {
  AreaAccumulator acc;
  for (const Triangle& tri : mesh.triangles) {
    const double area =
        triangle_area(mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]);
    const std::array<double, 3> r{rho_of(f[tri[0]], frame), rho_of(f[tri[1]], frame),
                                  rho_of(f[tri[2]], frame)};
    acc.add(r, area, std::min({r[0], r[1], r[2]}), std::max({r[0], r[1], r[2]}));
  }
  return acc.signature(length_scale(frame), frame.type);
}

}  // namespace reebdex
