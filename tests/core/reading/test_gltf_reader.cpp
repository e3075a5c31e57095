// glTF (.gltf text) through the contained Assimp reader: every triangle primitive, with the
// node's transform applied; strips and fans triangulated; points and lines left out and
// reported; buffers that are separate files embedded from disk, refused from bytes alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/reading/asset_reader.h"
#include "core/reading/gltf_buffers.h"
#include "core/reading/gltf_preflight.h"
#include "core/reading/mesh_reader.h"
#include "support/asset_files.h"

namespace reebdex {
namespace {

using testing::GltfPrimitive;
using testing::GltfScene;

// Two triangle primitives: one triangle, and a unit square as two indexed triangles; the node
// scales by 2 and translates by (1, 2, 3).
GltfScene two_primitives() {
  GltfScene scene;
  scene.primitives.push_back({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}, 4});
  scene.primitives.push_back({{{0, 0, 5}, {1, 0, 5}, {1, 1, 5}, {0, 1, 5}}, {0, 1, 2, 0, 2, 3}, 4});
  scene.translation = {1, 2, 3};
  scene.scale = {2, 2, 2};
  return scene;
}

bool has_position(const PolygonSoup& soup, Vec3 p) {
  return std::any_of(soup.positions.begin(), soup.positions.end(),
                     [&](Vec3 q) { return norm(q - p) < 1e-6; });
}

TEST(GltfReader, ReadsEveryTrianglePrimitiveWithTheNodeTransform) {
  auto soup = read_mesh(testing::gltf_text(two_primitives()), MeshFormat::gltf);
  ASSERT_TRUE(soup) << soup.error().code << ": " << soup.error().message;
  EXPECT_EQ(soup->faces.size(), 3u);  // one triangle + two
  EXPECT_EQ(soup->positions.size(), 7u);
  for (Vec3 p : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 1, 5}, Vec3{0, 1, 5}})
    EXPECT_TRUE(has_position(*soup, p * 2.0 + Vec3{1, 2, 3})) << p.x << " " << p.y << " " << p.z;
  EXPECT_FALSE(has_position(*soup, Vec3{1, 0, 0}));  // the untransformed corner is not there
  EXPECT_TRUE(soup->reading_repairs.empty());
}

TEST(GltfReader, TriangulatesStripsAndFans) {
  GltfScene scene;
  scene.primitives.push_back({{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {2, 0, 0}}, {}, 5});
  scene.primitives.push_back({{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {-1, 1, 1}}, {}, 6});
  auto soup = read_mesh(testing::gltf_text(scene), MeshFormat::gltf);
  ASSERT_TRUE(soup) << soup.error().message;
  EXPECT_EQ(soup->faces.size(), 6u);  // 5 - 2 of each
  for (const auto& face : soup->faces) EXPECT_EQ(face.size(), 3u);
}

TEST(GltfReader, LeavesOutPointsAndLinesAndSaysHowMany) {
  GltfScene scene = two_primitives();
  scene.primitives.push_back({{{0, 0, 9}, {1, 0, 9}, {2, 0, 9}, {3, 0, 9}}, {}, 0});  // 4 points
  scene.primitives.push_back({{{0, 1, 9}, {1, 1, 9}, {2, 1, 9}, {3, 1, 9}}, {}, 1});  // 2 lines
  auto soup = read_mesh(testing::gltf_text(scene), MeshFormat::gltf);
  ASSERT_TRUE(soup) << soup.error().message;
  EXPECT_EQ(soup->faces.size(), 3u);
  ASSERT_EQ(soup->reading_repairs.size(), 1u);
  EXPECT_EQ(soup->reading_repairs[0].kind, "ignored_points_and_lines");
  EXPECT_EQ(soup->reading_repairs[0].count, 6);
  EXPECT_NE(soup->reading_repairs[0].message.find("4 points and 2 line segments"),
            std::string::npos)
      << soup->reading_repairs[0].message;
}

TEST(GltfReader, OnlyPointsAndLinesIsNoFaces) {
  GltfScene scene;
  scene.primitives.push_back({{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {}, 0});
  auto soup = read_mesh(testing::gltf_text(scene), MeshFormat::gltf);
  ASSERT_FALSE(soup);
  EXPECT_EQ(soup.error().code, "mesh_no_faces");
  EXPECT_NE(soup.error().message.find("3 points"), std::string::npos) << soup.error().message;
}

TEST(GltfReader, ASeparateBufferIsRefusedFromBytesAlone) {
  auto soup = read_mesh(testing::gltf_text(two_primitives(), "scene.bin"), MeshFormat::unknown);
  ASSERT_FALSE(soup);
  EXPECT_EQ(soup.error().code, "mesh_buffer_missing");
  EXPECT_NE(soup.error().message.find("\"scene.bin\""), std::string::npos);
  EXPECT_NE(soup.error().message.find(".glb"), std::string::npos);  // says what to send instead
}

class GltfFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("reebdex_gltf_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_ / "sub");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
    return (dir_ / name).string();
  }
  std::filesystem::path dir_;
};

TEST_F(GltfFolder, BufferFilesBesideTheGltfAreEmbedded) {
  const GltfScene scene = two_primitives();
  write("sub/my%20scene.bin", "");  // percent-decoded: the file is "my scene.bin"
  write("sub/my scene.bin", testing::gltf_parts(scene).buffer);
  const std::string path = write("scene.gltf", testing::gltf_text(scene, "sub/my%20scene.bin"));
  auto soup = read_mesh_file(path);
  ASSERT_TRUE(soup) << soup.error().code << ": " << soup.error().message;
  EXPECT_EQ(soup->faces.size(), 3u);
  // The bytes reebdex stores read again on their own (a reindex has nothing else).
  auto bytes = read_mesh_file_bytes(path);
  ASSERT_TRUE(bytes);
  EXPECT_FALSE(check_gltf_before_reading(*bytes, false));  // no uri left but data: URIs
  std::filesystem::remove_all(dir_ / "sub");
  auto again = read_mesh(*bytes, MeshFormat::gltf);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(again->faces.size(), 3u);
}

TEST_F(GltfFolder, BufferUrisOutsideTheFolderAreRefused) {
  for (const std::string uri :
       {"../scene.bin", "sub/../../x.bin", "/etc/passwd", "file:///x.bin"}) {
    auto soup = read_mesh_file(write("scene.gltf", testing::gltf_text(two_primitives(), uri)));
    ASSERT_FALSE(soup) << uri;
    EXPECT_EQ(soup.error().code, "mesh_buffer_missing") << uri;
    EXPECT_NE(soup.error().message.find(uri), std::string::npos) << soup.error().message;
  }
  auto missing =
      read_mesh_file(write("scene.gltf", testing::gltf_text(two_primitives(), "no.bin")));
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, "mesh_buffer_missing");
}

// Hostile bytes that would make the reader allocate 4.8 GB of zeros: refused from the accessor's
// count before any library sees them (gltf_accessor_bounds.h).
TEST(GltfReader, AHugeSparseAccessorIsRefusedBeforeTheReader) {
  auto soup = read_mesh(testing::gltf_with_huge_sparse_accessor(), MeshFormat::gltf);
  ASSERT_FALSE(soup);
  EXPECT_EQ(soup.error().code, "mesh_expansion_limit") << soup.error().message;
  // and this process goes on reading
  EXPECT_TRUE(read_mesh(testing::gltf_text(two_primitives()), MeshFormat::gltf));
}

TEST(GltfReader, FormatFromNameAndContent) {
  EXPECT_EQ(mesh_format_from_name("x/Scene.GLTF"), MeshFormat::gltf);
  EXPECT_EQ(sniff_mesh_format(testing::gltf_text(two_primitives())), MeshFormat::gltf);
  EXPECT_EQ(sniff_mesh_format("{\"assets\": {}}"), MeshFormat::unknown);
  EXPECT_STREQ(mesh_format_name(MeshFormat::gltf), "gltf");
  EXPECT_EQ(mesh_format_from_name(mesh_format_name(MeshFormat::gltf)), MeshFormat::gltf);
}

}  // namespace
}  // namespace reebdex
