// 3MF through the contained lib3mf reader: a zip the test writes (stored, zlib's crc32) with two
// objects, both of which must be read, with their build items' transforms; the formats test
// set's 3MF files, on which Assimp crashed.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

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

// A build item's transform (3MF's row-vector order: the last three numbers translate).
TEST(ThreeMfReader, AppliesTheBuildItemsTransform) {
  const std::string bytes = testing::threemf_bytes({tetrahedron({0, 0, 0}), tetrahedron({0, 0, 0})},
                                                   "transform=\"2 0 0 0 1 0 0 0 1 0 0 10\"");
  auto soup = read_mesh(bytes, MeshFormat::threemf);
  ASSERT_TRUE(soup) << soup.error().code << ": " << soup.error().message;
  double max_x = 0, max_z = 0;
  for (Vec3 p : soup->positions) {
    max_x = std::max(max_x, p.x);
    max_z = std::max(max_z, p.z);
  }
  EXPECT_DOUBLE_EQ(max_x, 2);   // scaled along x
  EXPECT_DOUBLE_EQ(max_z, 11);  // translated along z
}

// Assimp 5.2.5 crashed on three of these and found nothing in pyramids.3mf; lib3mf reads them.
TEST(ThreeMfReader, ReadsTheFilesAssimpCrashesOn) {
  std::string dir = REEBDEX_SHARED_DIR;
  dir += "/datasets/formats/";
  if (!std::filesystem::exists(dir + "counterX.3MF")) GTEST_SKIP() << dir << " is not there";
  for (const char* name :
       {"counterX.3MF", "counterXP.3MF", "cube_and_sphere_same_name.3mf", "pyramids.3mf"}) {
    std::string path = dir;
    path += name;
    auto soup = read_mesh_file(path);
    ASSERT_TRUE(soup) << name << ": " << soup.error().code << ": " << soup.error().message;
    EXPECT_GT(soup->faces.size(), 1000u) << name;
  }
}

// A 1.5 KB zip found by fuzz_asset_reader (its first byte picks the format) on which Assimp's
// zip reader failed an assertion and aborted: lib3mf refuses it.
TEST(ThreeMfReader, AFuzzedZipIsRefused) {
  std::string path = REEBDEX_SOURCE_DIR;
  path += "/fuzz/corpus/fuzz_asset_reader/aborts-assimp-zip.3mf";
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  const std::string bytes = s.str();
  ASSERT_GT(bytes.size(), 1000u) << path;
  auto soup = read_mesh(std::string_view(bytes).substr(1), MeshFormat::threemf);
  ASSERT_FALSE(soup);
  EXPECT_EQ(soup.error().code, "mesh_parse_error") << soup.error().message;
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
