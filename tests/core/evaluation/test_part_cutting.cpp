// core/evaluation/part_cutting.h on a unit icosphere: the geodesic ball cut around a vertex keeps
// exactly the triangles within the radius that hang together with the centre, left open (it has a
// boundary), with the area of a spherical cap of that radius to within the mesh's resolution;
// a second piece within the radius but not joined to the centre is left out.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/evaluation/part_cutting.h"
#include "core/geodesics/fast_marching.h"
#include "core/mesh/edge_table.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

TEST(PartCutting, AGeodesicBallOfASphereIsAnOpenCapOfTheRightArea) {
  const TriangleMesh sphere = shapes::icosphere(4);
  const int centres[] = {0};
  const std::vector<double> distance = geodesic_distances(sphere, centres);
  for (const double radius : {0.4, 0.8, 1.2}) {
    SCOPED_TRACE(radius);
    const TriangleMesh part = cut_part(sphere, distance, 0, radius);
    ASSERT_GT(part.triangle_count(), 0);
    // A cap of geodesic radius r on the unit sphere: 2 pi (1 - cos r). The cut keeps only whole
    // triangles inside, so it falls short by about a ring of triangles.
    const double cap = 2 * std::numbers::pi * (1 - std::cos(radius));
    EXPECT_LT(surface_area(part), cap);
    EXPECT_GT(surface_area(part), 0.8 * cap);
    for (const Vec3& p : part.positions)  // every kept corner within r of the centre (great circle)
      EXPECT_LE(std::acos(std::clamp(p.x * sphere.positions[0].x + p.y * sphere.positions[0].y +
                                         p.z * sphere.positions[0].z,
                                     -1.0, 1.0)),
                radius * 1.01);
    EXPECT_FALSE(EdgeTable(part.triangles, part.vertex_count()).boundary_half_edges().empty());
  }
}

TEST(PartCutting, OnlyThePieceJoinedToTheCentreIsKept) {
  // Two spheres side by side, the distances of both made small: the ball of the first keeps the
  // first only.
  TriangleMesh two = shapes::icosphere(2);
  const std::size_t n = two.positions.size();
  const TriangleMesh second = shapes::icosphere(2);
  for (Vec3 p : second.positions) two.positions.push_back({p.x + 5, p.y, p.z});
  for (Triangle t : second.triangles)
    two.triangles.push_back({t[0] + int(n), t[1] + int(n), t[2] + int(n)});
  const std::vector<double> distance(two.positions.size(), 0.0);
  const TriangleMesh part = cut_part(two, distance, 0, 1.0);
  EXPECT_EQ(part.triangle_count(), int(second.triangles.size()));
  for (const Vec3& p : part.positions) EXPECT_LT(p.x, 2.0);
  EXPECT_EQ(cut_part(two, distance, 0, -1.0).triangle_count(), 0);
}

}  // namespace
}  // namespace reebdex
