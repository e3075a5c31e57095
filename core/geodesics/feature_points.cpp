#include "core/geodesics/feature_points.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geodesics/geodesic_ball.h"

namespace reebdex {
namespace {

int farthest(const std::vector<double>& d) {
  int best = 0;
  for (int v = 1; v < int(d.size()); ++v)
    if (d[v] > d[best] || (d[v] == d[best] && std::isinf(d[best]))) best = v;
  return best;
}

// Start of the diameter sweeps: the vertex farthest from the centroid (independent of rigid
// motions, scale and vertex numbering).
int sweep_start(const TriangleMesh& mesh) {
  Vec3 centroid;
  for (const Vec3& p : mesh.positions) centroid = centroid + p;
  centroid = centroid * (1.0 / std::max(1, mesh.vertex_count()));
  int best = 0;
  double best_distance = -1;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const double d = norm(mesh.positions[v] - centroid);
    if (d > best_distance) best = v, best_distance = d;
  }
  return best;
}

bool is_ring_maximum(const MeshConnectivity& connectivity, const std::vector<double>& f, int v) {
  for (int w : connectivity.ring(v))
    if (f[w] > f[v] || (f[w] == f[v] && w > v)) return false;
  return true;
}

// Vertices that are the largest value of f within geodesic distance `radius` (ring maxima first,
// then checked over the whole neighbourhood).
std::vector<char> neighbourhood_maxima(const MeshConnectivity& connectivity, GeodesicBall& ball,
                                       const std::vector<double>& f, double radius,
                                       const AnalysisDeadline& deadline) {
  std::vector<char> is_max(f.size(), 0);
  DeadlineTicker ticker(deadline);
  for (int v = 0; v < int(f.size()); ++v) {
    if (ticker.tick()) break;
    if (!is_ring_maximum(connectivity, f, v)) continue;
    bool highest = true;
    ball.visit(v, radius, [&](int w, double) { return highest = f[w] <= f[v]; });
    is_max[v] = highest;
  }
  return is_max;
}

}  // namespace

FeaturePoints feature_points(const TriangleMesh& mesh, const MeshConnectivity& connectivity,
                             const FastMarchingSolver& solver, const FeaturePointOptions& options,
                             const AnalysisDeadline& deadline) {
  FeaturePoints out;
  std::vector<double> f1, f2;
  constexpr double kWhole = std::numeric_limits<double>::infinity();
  // Repeated farthest-point sweeps until the diameter estimate stops growing, from the vertex
  // farthest from the centroid (already an extremity, which saves the usual first sweep).
  int v1 = sweep_start(mesh);
  solver.distances(std::span<const int>(&v1, 1), f1, kWhole, deadline);
  if (deadline.passed()) return out;
  int v2 = farthest(f1);
  for (int sweep = 0;; ++sweep) {
    solver.distances(std::span<const int>(&v2, 1), f2, kWhole, deadline);
    if (deadline.passed()) return out;
    const int v3 = farthest(f2);
    if (sweep == 4 || !(f2[v3] > f1[v2] * (1 + 1e-9))) break;
    v1 = v2, v2 = v3;
    f1.swap(f2);
  }
  out.diameter_start = v1, out.diameter_end = v2;
  out.diameter = f1[v2];
  const double radius = options.radius_fraction * out.diameter;

  GeodesicBall ball(mesh, connectivity);
  const std::vector<char> max1 = neighbourhood_maxima(connectivity, ball, f1, radius, deadline);
  const std::vector<char> max2 = neighbourhood_maxima(connectivity, ball, f2, radius, deadline);
  if (deadline.passed()) return out;
  std::vector<int> candidates;
  for (int v = 0; v < mesh.vertex_count(); ++v)
    if (max1[v] && v != v1 && v != v2) candidates.push_back(v);
  std::sort(candidates.begin(), candidates.end(),
            [&](int a, int b) { return f1[a] > f1[b] || (f1[a] == f1[b] && a < b); });
  candidates.insert(candidates.begin(), {v1, v2});

  // Keep a maximum of f1 that has a maximum of f2 within the radius, unless a kept point is
  // that close already.
  std::vector<char> kept(mesh.vertex_count(), 0);
  DeadlineTicker<64> ticker(deadline);  // each candidate visits a ball
  for (int c : candidates) {
    if (ticker.tick()) break;
    bool near_kept = false, near_max2 = c == v1 || c == v2;
    ball.visit(c, radius, [&](int w, double) {
      near_kept = near_kept || kept[w];
      near_max2 = near_max2 || max2[w];
      return !near_kept;
    });
    if (near_kept || !near_max2) continue;
    kept[c] = 1;
    out.vertices.push_back(c);
  }
  return out;
}

}  // namespace reebdex
