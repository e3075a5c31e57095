#include "core/reeb/chart_pieces.h"

#include <algorithm>
#include <cmath>

namespace reebdex {
namespace {

struct Corner {
  Vec3 p;
  double f;
};

// Keeps the part of a convex polygon where sign * (f - level) >= 0.
std::vector<Corner> clip(const std::vector<Corner>& polygon, double level, double sign) {
  std::vector<Corner> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Corner& a = polygon[i];
    const Corner& b = polygon[(i + 1) % polygon.size()];
    const double da = sign * (a.f - level), db = sign * (b.f - level);
    if (da >= 0) out.push_back(a);
    if ((da < 0) != (db < 0)) {
      const double t = da / (da - db);
      out.push_back({lerp(a.p, b.p, t), level});
    }
  }
  return out;
}

}  // namespace

std::vector<ChartPiece> chart_pieces(const TriangleMesh& mesh, std::span<const double> f,
                                     const ChartPartition& partition) {
  std::vector<ChartPiece> pieces;
  pieces.reserve(partition.piece_chart.size());
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    std::vector<Corner> triangle;
    double low = INFINITY, high = -INFINITY;
    for (int v : mesh.triangles[t]) {
      triangle.push_back({mesh.positions[v], f[v]});
      low = std::min(low, f[v]), high = std::max(high, f[v]);
    }
    for (int k = 0; k < partition.piece_count(t); ++k) {
      std::vector<Corner> piece = triangle;
      if (k > 0) piece = clip(piece, partition.piece_low(t, k, low), +1);
      if (k + 1 < partition.piece_count(t))
        piece = clip(piece, partition.piece_high(t, k, high), -1);
      if (piece.size() < 3) continue;
      ChartPiece out{{}, partition.piece_chart[partition.piece_offsets[t] + k], t};
      for (const Corner& c : piece) out.corners.push_back(c.p);
      pieces.push_back(std::move(out));
    }
  }
  return pieces;
}

}  // namespace reebdex
