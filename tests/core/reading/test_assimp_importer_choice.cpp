// A file is parsed by its format's importer or by none: Assimp hands a file its named importer
// refuses to every other importer by signature, so that a .gltf our checks passed was read as
// Collada from a "<COLLADA" inside one of its strings (core/reading/assimp_importer_choice.h).
#include <assimp/importerdesc.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <string>

#include "core/reading/assimp_importer_choice.h"
#include "core/reading/gltf_preflight.h"
#include "core/reading/mesh_reader.h"
#include "support/asset_files.h"

namespace reebdex {
namespace {

// One triangle as Collada, with single quotes: it sits in a JSON string unescaped.
const std::string kColladaTriangle =
    "<COLLADA xmlns='http://www.collada.org/2005/11/COLLADASchema' version='1.4.1'>"
    "<library_geometries><geometry id='g'><mesh><source id='p'>"
    "<float_array id='pa' count='9'>0 0 0 1 0 0 0 1 0</float_array><technique_common>"
    "<accessor source='#pa' count='3' stride='3'><param name='X' type='float'/>"
    "<param name='Y' type='float'/><param name='Z' type='float'/></accessor>"
    "</technique_common></source><vertices id='v'><input semantic='POSITION' source='#p'/>"
    "</vertices><triangles count='1'><input semantic='VERTEX' source='#v' offset='0'/>"
    "<p>0 1 2</p></triangles></mesh></geometry></library_geometries><library_visual_scenes>"
    "<visual_scene id='s'><node id='n'><instance_geometry url='#g'/></node></visual_scene>"
    "</library_visual_scenes><scene><instance_visual_scene url='#s'/></scene></COLLADA>";

// glTF 2.0 by our checks; Assimp's glTF 2 importer refuses it (its "profile" is not an object).
const std::string kGltfHidingCollada =
    R"({"asset":{"version":"2.0","profile":"x","generator":")" + kColladaTriangle + R"("}})";

TEST(AssimpImporterChoice, AGltfIsNotReadByAnotherImporter) {
  ASSERT_FALSE(check_gltf_before_reading(kGltfHidingCollada, false));  // it passes our checks
  auto soup = read_mesh(kGltfHidingCollada, MeshFormat::gltf);
  ASSERT_FALSE(soup) << "read " << soup->positions.size() << " vertices";
  EXPECT_EQ(soup.error().code, "mesh_parse_error") << soup.error().message;
  EXPECT_NE(soup.error().message.find("profile"), std::string::npos) << soup.error().message;
}

TEST(AssimpImporterChoice, AGlbIsNotReadByAnotherImporter) {
  const std::string glb = testing::glb_container(kGltfHidingCollada, "");
  ASSERT_FALSE(check_gltf_before_reading(glb, true));
  auto soup = read_mesh(glb, MeshFormat::glb);
  ASSERT_FALSE(soup) << "read " << soup->positions.size() << " vertices";
  EXPECT_EQ(soup.error().code, "mesh_parse_error") << soup.error().message;
  // glTF 2's own refusal, not the Collada importer's "malformed XML" of the container.
  EXPECT_NE(soup.error().message.find("profile"), std::string::npos) << soup.error().message;
}

TEST(AssimpImporterChoice, OneImporterIsLeftForEachAssimpFormat) {
  for (MeshFormat format : {MeshFormat::gltf, MeshFormat::glb, MeshFormat::dae, MeshFormat::fbx}) {
    Assimp::Importer importer;
    ASSERT_GT(importer.GetImporterCount(), 10u);
    ASSERT_FALSE(keep_only_importer_of(importer, format)) << mesh_format_name(format);
    ASSERT_EQ(importer.GetImporterCount(), 1u) << mesh_format_name(format);
    EXPECT_NE(
        std::string(importer.GetImporterInfo(0)->mFileExtensions).find(mesh_format_name(format)),
        std::string::npos);
  }
  Assimp::Importer importer;
  EXPECT_EQ(keep_only_importer_of(importer, MeshFormat::obj)->code, "internal_error");
}

}  // namespace
}  // namespace reebdex
