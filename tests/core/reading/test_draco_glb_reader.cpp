// Draco-compressed glTF primitives (KHR_draco_mesh_compression) through the contained Assimp
// reader: a GLB whose only primitive is a box encoded by libdraco in the test, under a node
// transform. Debian's Assimp 5.2.5 links libdraco, but does not decode this primitive (its
// importer finds the index accessor without data: the same with Assimp alone, outside reebdex),
// so such a file is refused with a parse error naming Assimp's reason, never a crash. The day
// Assimp decodes it, the second test says so.
#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <gtest/gtest.h>

#include <string>

#include "core/reading/mesh_reader.h"
#include "support/asset_files.h"

namespace reebdex {
namespace {

// The 12 triangles of the box [0,1]^3, positions quantised to 14 bits by the encoder.
struct DracoBox {
  std::string encoded;
  int position_id = 0;  // the Draco attribute's unique id, which the glTF extension names
};

DracoBox draco_box() {
  const float corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                              {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                            {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  draco::TriangleSoupMeshBuilder builder;
  builder.Start(12);
  const int position =
      builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  for (int f = 0; f < 12; ++f)
    builder.SetAttributeValuesForFace(position, draco::FaceIndex(f), corner[faces[f][0]],
                                      corner[faces[f][1]], corner[faces[f][2]]);
  std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 14);
  draco::EncoderBuffer buffer;
  EXPECT_TRUE(encoder.EncodeMeshToBuffer(*mesh, &buffer).ok());
  return {std::string(buffer.data(), buffer.size()), int(mesh->attribute(position)->unique_id())};
}

std::string draco_glb(const DracoBox& box) {
  const std::string size = std::to_string(box.encoded.size());
  const std::string json =
      R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_draco_mesh_compression"],)"
      R"("extensionsRequired":["KHR_draco_mesh_compression"],"scene":0,"scenes":[{"nodes":[0]}],)"
      R"("nodes":[{"mesh":0,"translation":[5,0,0]}],"meshes":[{"primitives":[{"attributes":)"
      R"({"POSITION":0},"indices":1,"mode":4,"extensions":{"KHR_draco_mesh_compression":)"
      R"({"bufferView":0,"attributes":{"POSITION":)" +
      std::to_string(box.position_id) +
      R"(}}}}]}],"accessors":[{"componentType":5126,"count":8,"type":"VEC3","min":[0,0,0],)"
      R"("max":[1,1,1]},{"componentType":5125,"count":36,"type":"SCALAR"}],)"
      R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" +
      size + R"(}],"buffers":[{"byteLength":)" + size + "}]}";
  return testing::glb_container(json, box.encoded);
}

TEST(DracoGlbReader, ADracoCompressedBoxIsRefusedWithAssimpsReason) {
  const std::string glb = draco_glb(draco_box());
  auto soup = read_mesh(glb, MeshFormat::glb);
  ASSERT_FALSE(soup);
  EXPECT_EQ(soup.error().code, "mesh_parse_error");
  EXPECT_NE(soup.error().message.find("Invalid accessor without data"), std::string::npos)
      << soup.error().message;
}

// The same file without Draco: the transform is applied and the box is read whole, so what the
// test above sees is Draco's, not the scene's.
TEST(DracoGlbReader, TheSameBoxUncompressedIsReadTransformed) {
  testing::GltfScene scene;
  testing::GltfPrimitive box;
  box.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                   {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  box.indices = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
  scene.primitives.push_back(box);
  scene.translation = {5, 0, 0};
  auto soup = read_mesh(testing::glb_bytes(scene), MeshFormat::glb);
  ASSERT_TRUE(soup) << soup.error().code << ": " << soup.error().message;
  EXPECT_EQ(soup->faces.size(), 12u);
  for (Vec3 q : soup->positions) EXPECT_GE(q.x, 5.0 - 1e-6);
}

}  // namespace
}  // namespace reebdex
