// Issue 10 item 2: one far vertex must not silently replace the shape. A sphere with one vertex
// moved 1e6 times farther out was analysed as a 5-triangle spike (every sphere face "degenerate"
// against the box the spike inflated), and at 1e15 refused as having no area. Now the vertex is
// removed and reported, the hole capped, and degeneracy is judged per face; a CAD box whose
// vertices crowd into a tiny detail keeps its corners and its tiny faces.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/cleaning/mesh_cleaning.h"
#include "core/pipeline/mesh_analysis.h"
#include "support/grid_box.h"
#include "support/mesh_encodings.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

const Repair* find_repair(const std::vector<Repair>& repairs, const std::string& kind) {
  for (const Repair& repair : repairs)
    if (repair.kind == kind) return &repair;
  return nullptr;
}

// The unit icosphere (2562 vertices) with vertex 0 moved `factor` times farther from the centre.
TriangleMesh sphere_with_far_vertex(double factor) {
  TriangleMesh mesh = shapes::icosphere(4);
  mesh.positions[0] = mesh.positions[0] * factor;
  return mesh;
}

class FarVertex : public ::testing::TestWithParam<double> {};

TEST_P(FarVertex, Issue10Item2_IsRemovedAndTheSphereKept) {
  const TriangleMesh mesh = sphere_with_far_vertex(GetParam());
  Result<CleanMesh> clean = clean_mesh(testing::soup_of(mesh));
  ASSERT_TRUE(clean.ok()) << clean.error().code << ": " << clean.error().message;
  const Repair* removed = find_repair(clean->repairs, "removed_outlier_vertices");
  ASSERT_NE(removed, nullptr);
  EXPECT_EQ(removed->count, 1);
  EXPECT_NE(removed->message.find("vertex 0,"), std::string::npos) << removed->message;
  EXPECT_NE(find_repair(clean->repairs, "filled_holes"), nullptr);
  EXPECT_EQ(find_repair(clean->repairs, "dropped_degenerate_faces"), nullptr);
  // Its 5 faces (vertex 0 is an icosahedron corner) replaced by a 5-triangle cap.
  EXPECT_EQ(clean->mesh.triangle_count(), mesh.triangle_count());
  EXPECT_NEAR(surface_area(clean->mesh), 4 * std::numbers::pi, 0.02 * 4 * std::numbers::pi);
  for (const Vec3& p : clean->mesh.positions) EXPECT_LE(norm(p), 1 + 1e-9);
}

TEST_P(FarVertex, Issue10Item2_TheSphereIsAnalysed) {
  auto a = analyse_polygon_soup(testing::soup_of(sphere_with_far_vertex(GetParam())));
  ASSERT_TRUE(a.ok()) << a.error().code << ": " << a.error().message;
  EXPECT_NEAR(a->signature.surface_area, 4 * std::numbers::pi, 0.02 * 4 * std::numbers::pi);
  EXPECT_NEAR(a->signature.feature_points.diameter, std::numbers::pi, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Issue10Item2, FarVertex, ::testing::Values(1e6, 1e15, 1e300));

TEST(outlier_vertices, Issue10Item2_AVertexTenTimesFartherIsAPartOfTheShape) {
  Result<CleanMesh> clean = clean_mesh(testing::soup_of(sphere_with_far_vertex(10)));
  ASSERT_TRUE(clean.ok());
  EXPECT_TRUE(clean->repairs.empty());
}

// Coordinates 0, then n lines across a detail `size` wide at 0.5, then 1.
std::vector<double> lines_with_detail(int n, double size) {
  std::vector<double> out = {0};
  for (int i = 0; i < n; ++i) out.push_back(0.5 + size * i / (n - 1));
  out.push_back(1);
  return out;
}

TEST(outlier_vertices, Issue10Item2_CadBoxWithATinyDetailKeepsItsCornersAndFaces) {
  // 94 % of the 7,688 vertices lie in a 1e-6 square on the top and bottom sides, so the box's
  // corners and edges are 1e5 robust radii from the centre; they are no needle tips, though, and
  // its 1e-16-area cells (below the old 1e-14 × diagonal² rule) have area for their size.
  const std::vector<double> xy = lines_with_detail(60, 1e-6);
  const TriangleMesh box = shapes::grid_box(xy, xy, {0, 1});
  Result<CleanMesh> clean = clean_mesh(testing::soup_of(box));
  ASSERT_TRUE(clean.ok()) << clean.error().code << ": " << clean.error().message;
  EXPECT_TRUE(clean->repairs.empty())
      << clean->repairs.front().kind << ": " << clean->repairs.front().message;
  EXPECT_EQ(clean->mesh.vertex_count(), box.vertex_count());
  EXPECT_EQ(clean->mesh.triangle_count(), box.triangle_count());
  EXPECT_NEAR(surface_area(clean->mesh), 6, 1e-9);
}

TEST(outlier_vertices, Issue10Item2_SmallMeshesAreNeverJudged) {
  // An icosahedron (12 vertices) with one corner pulled 1e6 times out: a spike, but on a mesh this
  // coarse every vertex is a part of the shape.
  TriangleMesh mesh = shapes::icosphere(0);
  mesh.positions[0] = mesh.positions[0] * 1e6;
  Result<CleanMesh> clean = clean_mesh(testing::soup_of(mesh));
  ASSERT_TRUE(clean.ok());
  EXPECT_EQ(find_repair(clean->repairs, "removed_outlier_vertices"), nullptr);
  EXPECT_EQ(clean->mesh.vertex_count(), 12);
}

}  // namespace
}  // namespace reebdex
