// From bytes to charts through the shared entry point: format sniffing, coarse meshes refined
// before analysis, and errors passed through with their codes.
#include <gtest/gtest.h>

#include "core/mesh/mesh_writing.h"
#include "core/pipeline/mesh_analysis.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

// The corner of a cube cut off: three right angles at the origin, so each of the four corners is
// an extremity (on a regular tetrahedron the farthest points are face centres instead).
TriangleMesh tetrahedron() {
  return {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
          {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
}

TEST(MeshAnalysis, TetrahedronIsRefinedAndGetsAFeaturePointPerCorner) {
  auto a = analyse_mesh_bytes(off_text(tetrahedron()), MeshFormat::off);
  ASSERT_TRUE(a.ok()) << a.error().code << ": " << a.error().message;
  ASSERT_FALSE(a->clean.repairs.empty());
  EXPECT_EQ(a->clean.repairs.back().kind, "subdivided_coarse_mesh");
  EXPECT_GE(a->clean.mesh.vertex_count(), 500);
  EXPECT_EQ(a->signature.feature_points.vertices.size(), 4u);
  for (const ReebChart& c : a->signature.charts)
    EXPECT_EQ(c.euler_characteristic, c.type == ChartType::disk ? 1 : 0);
}

TEST(MeshAnalysis, WithoutRefinementATetrahedronIsTooCoarse) {
  AnalysisOptions options;
  options.min_vertices = 0;
  auto a = analyse_mesh_bytes(off_text(tetrahedron()), MeshFormat::off, options);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().code, "mesh_too_coarse");
}

TEST(MeshAnalysis, FineMeshesAreNotRefined) {
  auto a = analyse_mesh_bytes(off_text(shapes::icosphere(3)), MeshFormat::off);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->clean.mesh.vertex_count(), 642);
  EXPECT_TRUE(a->clean.repairs.empty());
}

TEST(MeshAnalysis, UnknownFormatIsSniffedFromTheContent) {
  auto a = analyse_mesh_bytes(off_text(shapes::icosphere(3)), MeshFormat::unknown);
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a->clean.mesh.vertex_count(), 642);
}

TEST(MeshAnalysis, ReaderErrorsKeepTheirCode) {
  auto a = analyse_mesh_bytes("OFF\n3 1 0\n0 0 0\n1 0 0\n", MeshFormat::off);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().code, "mesh_truncated");
}

}  // namespace
}  // namespace reebdex
