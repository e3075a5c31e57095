// 3MF through the contained Assimp reader: a zip the test writes (stored, zlib's crc32) with two
// objects, both of which must be read.
#include <gtest/gtest.h>

#include "core/reading/mesh_reader.h"
#include "support/asset_files.h"

namespace reebdex {
namespace {

TriangleMesh tetrahedron(Vec3 at) {
  return {{at, at + Vec3{1, 0, 0}, at + Vec3{0, 1, 0}, at + Vec3{0, 0, 1}},
          {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
}

TEST(ThreeMfReader, ReadsBothObjects) {
  const std::string bytes =
      testing::threemf_bytes({tetrahedron({0, 0, 0}), tetrahedron({5, 0, 0})});
  ASSERT_EQ(sniff_mesh_format(bytes), MeshFormat::threemf);
  auto soup = read_mesh(bytes, MeshFormat::unknown);
  ASSERT_TRUE(soup) << soup.error().code << ": " << soup.error().message;
  EXPECT_EQ(soup->faces.size(), 8u);
  EXPECT_EQ(soup->positions.size(), 8u);
  double max_x = 0;
  for (Vec3 p : soup->positions) max_x = std::max(max_x, p.x);
  EXPECT_DOUBLE_EQ(max_x, 6);  // the second object is there
}

TEST(ThreeMfReader, FormatFromNameAndContent) {
  EXPECT_EQ(mesh_format_from_name("part.3MF"), MeshFormat::threemf);
  EXPECT_STREQ(mesh_format_name(MeshFormat::threemf), "3mf");
  EXPECT_EQ(mesh_format_from_name("3mf"), MeshFormat::threemf);
  // A zip without the model part is not a 3MF.
  EXPECT_EQ(sniff_mesh_format(testing::stored_zip({{"readme.txt", "hello"}})), MeshFormat::unknown);
}

TEST(ThreeMfReader, AZipWithoutAModelIsRefused) {
  auto soup = read_mesh(testing::stored_zip({{"readme.txt", "hello"}}), MeshFormat::threemf);
  ASSERT_FALSE(soup);
  EXPECT_TRUE(soup.error().code == "mesh_parse_error" || soup.error().code == "mesh_empty")
      << soup.error().code << ": " << soup.error().message;
}

}  // namespace
}  // namespace reebdex
