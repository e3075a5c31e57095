// GLB (binary glTF) through the contained Assimp reader: the JSON and binary chunks written by
// the test, the node transform applied to both primitives.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/reading/mesh_reader.h"
#include "support/asset_files.h"

namespace reebdex {
namespace {

using testing::GltfScene;

TEST(GlbReader, ReadsBothPrimitivesTransformed) {
  GltfScene scene;
  scene.primitives.push_back({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}, 4});
  scene.primitives.push_back({{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}, {0, 2, 1}, 4});
  scene.translation = {10, 0, -1};
  scene.scale = {3, 1, 1};
  const std::string glb = testing::glb_bytes(scene);
  ASSERT_EQ(sniff_mesh_format(glb), MeshFormat::glb);
  auto soup = read_mesh(glb, MeshFormat::unknown);  // recognised from its magic
  ASSERT_TRUE(soup) << soup.error().code << ": " << soup.error().message;
  ASSERT_EQ(soup->faces.size(), 2u);
  for (Vec3 p : {Vec3{10, 0, -1}, Vec3{13, 0, -1}, Vec3{10, 1, -1}, Vec3{13, 0, 0}}) {
    EXPECT_TRUE(std::any_of(soup->positions.begin(), soup->positions.end(),
                            [&](Vec3 q) { return norm(q - p) < 1e-6; }))
        << p.x << " " << p.y << " " << p.z;
  }
}

TEST(GlbReader, FormatFromNameAndContent) {
  EXPECT_EQ(mesh_format_from_name("model.GLB"), MeshFormat::glb);
  EXPECT_STREQ(mesh_format_name(MeshFormat::glb), "glb");
  // The magic alone is not enough: the length field must be the file's.
  EXPECT_NE(sniff_mesh_format(std::string("glTF\2\0\0\0\xff\0\0\0", 12)), MeshFormat::glb);
}

TEST(GlbReader, GarbageAfterTheMagicIsAParseError) {
  std::string glb = testing::glb_bytes({{{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}, 4}}});
  glb.replace(20, 8, "not json");
  auto soup = read_mesh(glb, MeshFormat::glb);
  ASSERT_FALSE(soup);
  EXPECT_EQ(soup.error().code, "mesh_parse_error") << soup.error().message;
}

// trimesh writes "asset" after "buffers"; Assimp 5.2 alone would find "no suitable reader".
TEST(GlbReader, ReadsAGlbWhoseAssetComesLate) {
  std::string path = REEBDEX_SHARED_DIR;
  path += "/datasets/formats/cube.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not there";
  auto soup = read_mesh_file(path);
  ASSERT_TRUE(soup) << soup.error().code << ": " << soup.error().message;
  EXPECT_EQ(soup->faces.size(), 12u);
}

}  // namespace
}  // namespace reebdex
