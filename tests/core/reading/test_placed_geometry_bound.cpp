// Instancing is bounded by the file's size (issue 28): a small GLB placing one mesh 3,000 times
// became a 1.93M-vertex analysis; now refused from the counts before any vertex is copied.
#include <gtest/gtest.h>

#include "core/reading/mesh_reader.h"
#include "core/reading/placed_geometry_bound.h"
#include "support/hostile_gltf.h"

namespace reebdex::testing {
namespace {

TEST(PlacedGeometryBound, OneMeshPlacedThreeThousandTimesIsRefused) {
  const std::string glb = glb_instancing(600, 3000);  // 1.8M vertices placed from ~140 kB
  ASSERT_LT(glb.size(), 200'000u);
  auto soup = read_mesh(glb, MeshFormat::glb);
  ASSERT_FALSE(soup);
  EXPECT_EQ(soup.error().code, "mesh_expansion_limit") << soup.error().message;
  // A few instances read.
  auto few = read_mesh(glb_instancing(600, 4), MeshFormat::glb);
  ASSERT_TRUE(few) << few.error().message;
  EXPECT_EQ(few->positions.size(), 2400u);
}

TEST(PlacedGeometryBound, TheBoundGrowsWithTheFile) {
  EXPECT_FALSE(check_placed_geometry(kMinPlacedVertices, kMinPlacedTriangles, 10));
  EXPECT_TRUE(check_placed_geometry(kMinPlacedVertices + 1, 0, 10));
  EXPECT_TRUE(check_placed_geometry(0, kMinPlacedTriangles + 1, 10));
  EXPECT_FALSE(check_placed_geometry(1'000'000, 2'000'000, 1'000'000));
}

}  // namespace
}  // namespace reebdex::testing
