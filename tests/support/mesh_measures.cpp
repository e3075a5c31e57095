#include "support/mesh_measures.h"

#include "support/shape_geometry.h"

namespace reebdex::shapes {

int euler_characteristic(const TriangleMesh& mesh) {
  const int edges = static_cast<int>(unique_edge_keys(mesh).size());
  return mesh.vertex_count() - edges + mesh.triangle_count();
}

double signed_volume(const TriangleMesh& mesh) {
  double v = 0;
  for (const Triangle& t : mesh.triangles)
    v += dot(mesh.positions[t[0]], cross(mesh.positions[t[1]], mesh.positions[t[2]]));
  return v / 6.0;
}

}  // namespace reebdex::shapes
