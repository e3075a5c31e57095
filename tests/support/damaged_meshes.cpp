#include "support/damaged_meshes.h"

#include <cstddef>

#include "support/shapes.h"

namespace reebdex::testing {

TriangleMesh capsule() {
  return shapes::limb(0, 16);
}

TriangleMesh two_components() {
  TriangleMesh mesh = capsule();
  const TriangleMesh ball = shapes::icosphere(1, 0.4);
  const int offset = mesh.vertex_count();
  for (Vec3 p : ball.positions) mesh.positions.push_back(p + Vec3{0, 3, 0});
  for (Triangle t : ball.triangles)
    mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return mesh;
}

TriangleMesh with_duplicate_faces() {
  TriangleMesh mesh = capsule();
  for (int i = 0; i < 5; ++i) mesh.triangles.push_back(mesh.triangles[std::size_t(i * 40)]);
  return mesh;
}

TriangleMesh with_small_hole() {
  TriangleMesh mesh = capsule();
  mesh.triangles.erase(mesh.triangles.begin() + 100);
  return mesh;
}

TriangleMesh cut_in_half() {
  TriangleMesh mesh = capsule();
  mesh.triangles.resize(mesh.triangles.size() / 2);
  return mesh;
}

TriangleMesh with_fin() {
  TriangleMesh mesh = capsule();
  const Triangle t = mesh.triangles[0];
  mesh.positions.push_back(mesh.positions[std::size_t(t[0])] + Vec3{0, 0, 2});
  mesh.triangles.push_back({t[0], t[1], mesh.vertex_count() - 1});
  return mesh;
}

}  // namespace reebdex::testing
