#include "core/geodesics/geodesic_ball.h"

#include <cmath>
#include <queue>

namespace reebdex {

GeodesicBall::GeodesicBall(const TriangleMesh& mesh, const MeshConnectivity& connectivity)
    : mesh_(mesh), connectivity_(connectivity), distance_(mesh.vertex_count(), INFINITY) {}

void GeodesicBall::visit(int centre, double radius, const std::function<bool(int, double)>& visit) {
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  distance_[centre] = 0;
  touched_.push_back(centre);
  heap.push({0.0, centre});
  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d > distance_[v]) continue;
    if (!visit(v, d)) break;
    for (int w : connectivity_.ring(v)) {
      const double dw = d + norm(mesh_.positions[w] - mesh_.positions[v]);
      if (dw <= radius && dw < distance_[w]) {
        if (std::isinf(distance_[w])) touched_.push_back(w);
        distance_[w] = dw;
        heap.push({dw, w});
      }
    }
  }
  for (int v : touched_) distance_[v] = INFINITY;
  touched_.clear();
}

}  // namespace reebdex
