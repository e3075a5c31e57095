// Instancing is bounded by the file's size: a small GLB placing one mesh 3,000 times
// became a 1.93M-vertex analysis; now refused from the counts before any vertex is copied.
#include <gtest/gtest.h>

#include <cmath>

#include "core/reading/mesh_reader.h"
#include "core/reading/placed_geometry_bound.h"
#include "support/asset_files.h"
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

// The same with 3MF build items: one object placed 3,000 times.
TEST(PlacedGeometryBound, A3mfObjectBuiltThreeThousandTimesIsRefused) {
  TriangleMesh fan;
  for (int i = 0; i < 600; ++i)
    fan.positions.push_back({std::cos(i * 0.01), std::sin(i * 0.01), 0.001 * i});
  for (int i = 1; i + 1 < 600; ++i) fan.triangles.push_back({0, i, i + 1});
  std::string more_items;  // closes the last item and opens the next, up to 3,000
  for (int i = 1; i < 3000; ++i) more_items += "/><item objectid=\"1\" ";
  const std::string package = threemf_bytes({fan}, more_items);
  ASSERT_LT(package.size(), 300'000u);
  auto soup = read_mesh(package, MeshFormat::threemf);
  ASSERT_FALSE(soup);
  EXPECT_EQ(soup.error().code, "mesh_expansion_limit") << soup.error().message;
  EXPECT_TRUE(read_mesh(threemf_bytes({fan}), MeshFormat::threemf));
}

TEST(PlacedGeometryBound, A3mfComponentTreeOfObjectsWithoutTrianglesIsRefused) {
  // 2^24 visits from 4 kB: 8 s of walking before, then "mesh_empty".
  const std::string package = threemf_component_tree(24);
  ASSERT_LT(package.size(), 8000u);
  auto soup = read_mesh(package, MeshFormat::threemf);
  ASSERT_FALSE(soup);
  EXPECT_EQ(soup.error().code, "mesh_expansion_limit") << soup.error().message;
  // A small tree is walked through: it has no triangles.
  auto small = read_mesh(threemf_component_tree(4), MeshFormat::threemf);
  ASSERT_FALSE(small);
  EXPECT_EQ(small.error().code, "mesh_empty") << small.error().message;
}

TEST(PlacedGeometryBound, TheBoundGrowsWithTheFile) {
  EXPECT_FALSE(check_placed_geometry(kMinPlacedVertices, kMinPlacedTriangles, 10));
  EXPECT_TRUE(check_placed_geometry(kMinPlacedVertices + 1, 0, 10));
  EXPECT_TRUE(check_placed_geometry(0, kMinPlacedTriangles + 1, 10));
  EXPECT_FALSE(check_placed_geometry(1'000'000, 2'000'000, 1'000'000));
}

}  // namespace
}  // namespace reebdex::testing
