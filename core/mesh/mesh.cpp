#include "core/mesh/mesh.h"

#include <utility>

namespace reebdex {

double surface_area(const TriangleMesh& mesh) {
  double area = 0;
  for (const Triangle& t : mesh.triangles)
    area += triangle_area(mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]);
  return area;
}

PolygonSoup polygon_soup(TriangleMesh&& mesh) {
  PolygonSoup soup;
  soup.positions = std::move(mesh.positions);
  soup.faces.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) soup.faces.push_back({t[0], t[1], t[2]});
  mesh = TriangleMesh{};
  return soup;
}

}  // namespace reebdex
