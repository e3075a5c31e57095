// The continuous principal frame (core/signatures/principal_frame.h): the centroid, axes and mean
// radius of a surface, integrated over its area, on shapes whose answers are known.
#include <gtest/gtest.h>

#include <cmath>

#include "core/signatures/principal_frame.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

TriangleMesh stretched(TriangleMesh mesh, Vec3 factors, Vec3 shift) {
  for (Vec3& p : mesh.positions)
    p = Vec3{p.x * factors.x, p.y * factors.y, p.z * factors.z} + shift;
  return mesh;
}

// An ellipsoid with semi-axes 1 (x), 3 (y), 2 (z) shifted by (5, -1, 2): the largest variance is
// along y, then z, then x; the centre is the shift.
TEST(PrincipalFrame, FindsAnEllipsoidsAxesInOrderOfVariance) {
  const auto frame = principal_frame(stretched(shapes::icosphere(4), {1, 3, 2}, {5, -1, 2}));
  ASSERT_TRUE(frame) << frame.error().message;
  EXPECT_NEAR(frame->centre.x, 5, 1e-9);
  EXPECT_NEAR(frame->centre.y, -1, 1e-9);
  EXPECT_NEAR(frame->centre.z, 2, 1e-9);
  EXPECT_NEAR(std::abs(frame->axes[0].y), 1, 1e-9);
  EXPECT_NEAR(std::abs(frame->axes[1].z), 1, 1e-9);
  EXPECT_NEAR(std::abs(frame->axes[2].x), 1, 1e-9);
  EXPECT_GT(frame->variances[0], frame->variances[1]);
  EXPECT_GT(frame->variances[1], frame->variances[2]);
}

// The frame is a rotation of the model's axes, never a mirror: a mirrored frame would make a
// shape and its mirror image look the same and a shape differ from itself.
TEST(PrincipalFrame, IsRightHanded) {
  const auto frame = principal_frame(stretched(shapes::icosphere(3), {1, 3, 2}, {}));
  ASSERT_TRUE(frame);
  const Vec3 c = cross(frame->axes[0], frame->axes[1]);
  EXPECT_NEAR(dot(c, frame->axes[2]), 1, 1e-12);
}

// A unit sphere's surface lies at distance 1 from its centre (the icosphere's flat triangles a
// little inside: 0.3 % at 4 subdivisions).
TEST(PrincipalFrame, MeanRadiusOfAUnitSphereIsOne) {
  const auto frame = principal_frame(shapes::icosphere(4));
  ASSERT_TRUE(frame);
  EXPECT_NEAR(frame->mean_radius, 1, 5e-3);
  const auto doubled = principal_frame(stretched(shapes::icosphere(4), {2, 2, 2}, {1, 1, 1}));
  ASSERT_TRUE(doubled);
  EXPECT_NEAR(doubled->mean_radius, 2 * frame->mean_radius, 1e-9);
}

// Integrated over area, not averaged over vertices: refining one half of a surface (more
// vertices there, same shape) does not move the centre towards it.
TEST(PrincipalFrame, DoesNotFollowTheTessellation) {
  const TriangleMesh coarse = shapes::icosphere(2);
  TriangleMesh uneven = coarse;
  // Split every triangle of the upper half in three at its centroid: same surface, more vertices.
  std::vector<Triangle> triangles;
  for (const Triangle& t : coarse.triangles) {
    const Vec3 a = coarse.positions[t[0]], b = coarse.positions[t[1]], c = coarse.positions[t[2]];
    if (a.z + b.z + c.z <= 0) {
      triangles.push_back(t);
      continue;
    }
    const int m = uneven.vertex_count();
    uneven.positions.push_back((a + b + c) * (1.0 / 3));
    triangles.push_back({t[0], t[1], m});
    triangles.push_back({t[1], t[2], m});
    triangles.push_back({t[2], t[0], m});
  }
  uneven.triangles = triangles;
  const auto a = principal_frame(coarse), b = principal_frame(uneven);
  ASSERT_TRUE(a && b);
  EXPECT_NEAR(norm(a->centre - b->centre), 0, 1e-12);
  EXPECT_NEAR(a->mean_radius, b->mean_radius, 1e-3);
}

TEST(PrincipalFrame, RefusesASurfaceWithoutArea) {
  TriangleMesh flat;
  flat.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}};
  const auto frame = principal_frame(flat);
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, "rigid_descriptor_failed");
  EXPECT_FALSE(principal_frame(TriangleMesh{}));
}

}  // namespace
}  // namespace reebdex
