// Collada (.dae) through the contained Assimp reader: a file the test writes (one triangle list
// of a tetrahedron under a translated node; Y up, which Assimp keeps, where a Z-up file is
// rotated by its root node) and a cube from the formats test set. A file whose instance names
// another document, one that exists, is refused before Assimp.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/reading/collada_references.h"
#include "core/reading/mesh_reader.h"

namespace reebdex {
namespace {

const char* kTetrahedron = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tet" name="tet"><mesh>
      <source id="tet-pos">
        <float_array id="tet-pos-array" count="12">0 0 0 1 0 0 0 1 0 0 0 1</float_array>
        <technique_common><accessor source="#tet-pos-array" count="4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="tet-vtx"><input semantic="POSITION" source="#tet-pos"/></vertices>
      <triangles count="4"><input semantic="VERTEX" source="#tet-vtx" offset="0"/>
        <p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="scene">
    <node id="n"><translate>0 0 7</translate><instance_geometry url="#tet"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";

TEST(DaeReader, ReadsTheTrianglesUnderTheNodeTransform) {
  ASSERT_EQ(sniff_mesh_format(kTetrahedron), MeshFormat::dae);
  auto soup = read_mesh(kTetrahedron, MeshFormat::unknown);
  ASSERT_TRUE(soup) << soup.error().code << ": " << soup.error().message;
  EXPECT_EQ(soup->faces.size(), 4u);
  double min_z = 1e9;
  for (Vec3 p : soup->positions) min_z = std::min(min_z, p.z);
  EXPECT_NEAR(min_z, 7, 1e-6);
}

TEST(DaeReader, ReadsACubeFromTheFormatsSet) {
  std::string path = REEBDEX_SHARED_DIR;
  path += "/datasets/formats/blue_cube.dae";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not there";
  auto soup = read_mesh_file(path);
  ASSERT_TRUE(soup) << soup.error().code << ": " << soup.error().message;
  EXPECT_EQ(soup->faces.size(), 12u);
}

TEST(DaeReader, FormatFromName) {
  EXPECT_EQ(mesh_format_from_name("a.DAE"), MeshFormat::dae);
  EXPECT_EQ(mesh_format_from_name("a.fbx"), MeshFormat::fbx);
  EXPECT_STREQ(mesh_format_name(MeshFormat::dae), "dae");
  EXPECT_STREQ(mesh_format_name(MeshFormat::fbx), "fbx");
  EXPECT_EQ(sniff_mesh_format("; FBX 7.4.0 project file\n"), MeshFormat::fbx);
  EXPECT_EQ(sniff_mesh_format(std::string("Kaydara FBX Binary  \0", 21)), MeshFormat::fbx);
}

// The tetrahedron with its node's instance_geometry url replaced.
std::string tetrahedron_instancing(const std::string& url) {
  std::string text = kTetrahedron;
  const std::string local = "<instance_geometry url=\"#tet\"/>";
  return text.replace(text.find(local), local.size(), "<instance_geometry url=\"" + url + "\"/>");
}

TEST(DaeReader, AnInstanceOfAnotherFileIsRefused) {
  const auto other = std::filesystem::temp_directory_path() /
                     ("reebdex-other-" + std::to_string(::getpid()) + ".dae");
  std::ofstream(other) << kTetrahedron;
  for (const std::string& url : {other.string() + "#tet", "file://" + other.string() + "#tet",
                                 other.filename().string() + "#tet"}) {
    auto soup = read_mesh(tetrahedron_instancing(url), MeshFormat::dae);
    ASSERT_FALSE(soup) << url;
    EXPECT_EQ(soup.error().code, "mesh_external_reference") << url;
    EXPECT_NE(soup.error().message.find(url), std::string::npos) << soup.error().message;
  }
  std::filesystem::remove(other);
  EXPECT_TRUE(read_mesh(tetrahedron_instancing("#tet"), MeshFormat::dae));
}

TEST(DaeReader, OnlyReferenceAttributesAreLookedAt) {
  EXPECT_FALSE(refuse_collada_external_references("<source id=\"x\"/><p>url = 3</p>"));
  EXPECT_TRUE(refuse_collada_external_references("<include url = 'x.fx'/>"));
  EXPECT_TRUE(refuse_collada_external_references("<input\nsource=\"other.dae#a\"/>"));
}

}  // namespace
}  // namespace reebdex
