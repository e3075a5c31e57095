// Reeb graph and chart topology on generated shapes of known genus: loops == genus, every chart a
// disk (Euler characteristic 1) or an annulus (0), chart areas summing to the surface area.
#include <gtest/gtest.h>

#include <cmath>

#include "core/signatures/shape_signature.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

void expect_valid_charts(const TriangleMesh& mesh, const ShapeSignature& s, int genus) {
  EXPECT_EQ(s.reeb_graph.loops(), genus);
  EXPECT_EQ(s.reeb_graph.arcs.size(), s.charts.size());
  double area = 0;
  for (const ReebChart& c : s.charts) {
    EXPECT_EQ(c.euler_characteristic, c.type == ChartType::disk ? 1 : 0) << "chart " << c.id;
    area += c.area_ratio * s.surface_area;
    for (float lambda : c.signature) EXPECT_TRUE(std::isfinite(lambda) && lambda >= 0);
  }
  EXPECT_NEAR(area / surface_area(mesh), 1.0, 1e-6);
}

int count(const ShapeSignature& s, ChartType type) {
  int n = 0;
  for (const ReebChart& c : s.charts) n += c.type == type;
  return n;
}

TEST(ReebCharts, SphereHasOnlyDisks) {
  const TriangleMesh sphere = shapes::icosphere(4);
  auto s = compute_shape_signature(sphere, 0);
  ASSERT_TRUE(s.ok()) << s.error().message;
  expect_valid_charts(sphere, *s, 0);
  EXPECT_GE(s->charts.size(), 2u);
}

class BodyWithLimbs : public ::testing::TestWithParam<int> {};

TEST_P(BodyWithLimbs, EveryLimbTipIsAFeaturePointWithItsDisk) {
  const int limbs = GetParam();
  const TriangleMesh body = shapes::body_with_limbs(limbs, 12);
  auto s = compute_shape_signature(body, 0);
  ASSERT_TRUE(s.ok()) << s.error().message;
  expect_valid_charts(body, *s, 0);
  for (const Vec3& direction : shapes::limb_directions(limbs)) {
    const Vec3 tip = direction * 2.8;
    double nearest = INFINITY;
    for (int v : s->feature_points.vertices)
      nearest = std::min(nearest, norm(body.positions[v] - tip));
    EXPECT_LT(nearest, 0.3) << "no feature point at the limb tip " << tip.x << "," << tip.y << ","
                            << tip.z;
  }
  EXPECT_GE(count(*s, ChartType::disk), limbs);
}

INSTANTIATE_TEST_SUITE_P(OneToSixLimbs, BodyWithLimbs, ::testing::Range(1, 7));

TEST(ReebCharts, TorusHasOneLoopAndAnnuli) {
  const TriangleMesh torus = shapes::uv_torus(96, 32, 2.0, 0.6);
  auto s = compute_shape_signature(torus, 1);
  ASSERT_TRUE(s.ok()) << s.error().message;
  expect_valid_charts(torus, *s, 1);
  EXPECT_GE(count(*s, ChartType::annulus), 2);
}

class GenusSurface : public ::testing::TestWithParam<int> {};

TEST_P(GenusSurface, LoopsEqualGenus) {
  const int genus = GetParam();
  const TriangleMesh mesh = shapes::genus_surface(genus, 10);
  ASSERT_EQ(shapes::euler_characteristic(mesh), 2 - 2 * genus);
  auto s = compute_shape_signature(mesh, genus);
  ASSERT_TRUE(s.ok()) << s.error().message;
  expect_valid_charts(mesh, *s, genus);
  EXPECT_GE(count(*s, ChartType::annulus), 2 * genus);
}

INSTANTIATE_TEST_SUITE_P(GenusTwoAndThree, GenusSurface, ::testing::Values(2, 3));

TEST(ReebCharts, WrongGenusIsDetected) {
  // The loops == genus check is real: claiming genus 1 for a sphere fails.
  auto s = compute_shape_signature(shapes::icosphere(3), 1);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, "reeb_loops_mismatch");
}

TEST(ReebCharts, PersistenceThresholdMergesSmallBranches) {
  const TriangleMesh body = shapes::body_with_limbs(4, 12);
  SignatureOptions none, strong;
  none.persistence_fraction = 0;
  strong.persistence_fraction = 0.2;
  auto a = compute_shape_signature(body, 0, none), b = compute_shape_signature(body, 0, strong);
  ASSERT_TRUE(a.ok() && b.ok());
  // Measured: 78 charts without simplification, 7 at 0.2; the four limb tips keep their disks.
  EXPECT_LT(b->charts.size(), a->charts.size() / 2);
  EXPECT_GE(count(*b, ChartType::disk), 4);
  expect_valid_charts(body, *a, 0);
  expect_valid_charts(body, *b, 0);
}

}  // namespace
}  // namespace reebdex
