// The vertices within a geodesic radius of a centre, visited at a cost proportional to the ball
// rather than to the mesh. Distances are shortest paths along edges (a few per cent above the
// true geodesic), which is what neighbourhood tests such as "a maximum within radius r" need.
// Scratch space is kept between calls; one object per thread.
#pragma once

#include <functional>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/mesh_connectivity.h"

namespace reebdex {

class GeodesicBall {
 public:
  GeodesicBall(const TriangleMesh& mesh, const MeshConnectivity& connectivity);

  // Calls visit(vertex, distance) for every vertex within `radius` of `centre`, nearest first,
  // until visit returns false.
  void visit(int centre, double radius, const std::function<bool(int, double)>& visit);

 private:
  const TriangleMesh& mesh_;
  const MeshConnectivity& connectivity_;
  std::vector<double> distance_;
  std::vector<int> touched_;
};

}  // namespace reebdex
