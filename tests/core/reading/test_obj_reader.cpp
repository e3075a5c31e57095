// OBJ reading: vertex and face lines, every corner syntax, relative indices, the lines that are
// skipped, and an exact error for every defect.
#include "core/reading/mesh_reader.h"
#include "support/io_test_meshes.h"

namespace reebdex {
namespace {

using namespace io_test;

Result<PolygonSoup> read_obj_text(std::string_view text, const ReadOptions& options = {}) {
  return read_mesh(text, MeshFormat::obj, options);
}

std::string to_obj(const SampleMesh& mesh) {
  std::string out = "# written by the test\no sample\n";
  char line[128];
  for (Vec3 p : mesh.positions) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
    out += line;
  }
  for (const auto& face : mesh.faces) {
    out += 'f';
    for (std::int64_t v : face) out += ' ' + std::to_string(v + 1);
    out += '\n';
  }
  return out;
}

TEST(obj_reader, ReadsTetrahedronCubeAndOctahedron) {
  for (const SampleMesh& mesh : {tetrahedron(), cube(), octahedron()}) {
    Result<PolygonSoup> soup = read_obj_text(to_obj(mesh));
    ASSERT_TRUE(soup.ok()) << soup.error().message;
    expect_same_positions(soup->positions, mesh.positions);
    EXPECT_EQ(soup->faces, mesh.faces);
  }
}

TEST(obj_reader, EveryCornerSyntaxAndRelativeIndices) {
  Result<PolygonSoup> soup = read_obj_text(
      "mtllib cube.mtl\n"
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1 1.0\n"  // optional w
      "vt 0 0\nvt 1 0\nvt 0 1\n"
      "vn 0 0 1\n"
      "g part\ns off\nusemtl red\n"
      "f 1 3 2\n"
      "f 1/1 2/2 4/3\n"
      "f 1/1/1 4/2/1 3/3/1\n"
      "f 2//1 3//1 4//1\n"
      "f -4 -3 -1\n"  // relative: vertices 1, 2, 4
      "l 1 2\n"
      "p 1\n");
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  EXPECT_EQ(soup->positions.size(), 4u);
  EXPECT_DOUBLE_EQ(soup->positions[3].z, 1);
  EXPECT_EQ(soup->faces, (std::vector<std::vector<std::int64_t>>{
                             {0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 1, 3}}));
}

TEST(obj_reader, RelativeIndicesCountFromTheLatestVertex) {
  Result<PolygonSoup> soup =
      read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 0 0 1\nf -4 -1 -3\n");
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  EXPECT_EQ(soup->faces, (std::vector<std::vector<std::int64_t>>{{0, 1, 2}, {0, 3, 1}}));
}

TEST(obj_reader, PolygonsOfAnySizeAndColouredVertices) {
  Result<PolygonSoup> soup = read_obj_text(
      "v 1 0 0 1 0 0\nv 0.5 0.8 0 0 1 0\nv -0.5 0.8 0 0 0 1\nv -1 0 0 1 1 1\n"
      "v -0.5 -0.8 0 0 0 0\nv 0.5 -0.8 0 1 1 0\n"
      "f 1 2 3 4 5 6\n");
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  EXPECT_DOUBLE_EQ(soup->positions[1].y, 0.8);
  EXPECT_DOUBLE_EQ(soup->positions[1].z, 0);
  EXPECT_EQ(soup->faces, (std::vector<std::vector<std::int64_t>>{{0, 1, 2, 3, 4, 5}}));
}

TEST(obj_reader, CrLfLineEndsAndComments) {
  Result<PolygonSoup> soup =
      read_obj_text("# comment\r\nv 0 0 0 # here\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3 # tri\r\n");
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  EXPECT_EQ(soup->faces, (std::vector<std::vector<std::int64_t>>{{0, 1, 2}}));
}

// The continuation of wallhole.obj (formats test set): "f 1/1/1 2/2/2 \" then the rest.
TEST(obj_reader, ABackslashContinuesAFaceOnTheNextLine) {
  Result<PolygonSoup> soup = read_obj_text(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1/1/1 2/2/2 \\\r\n3/3/3 4/4/4\r\nf 1 3 \\\n  4\n");
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  EXPECT_EQ(soup->faces, (std::vector<std::vector<std::int64_t>>{{0, 1, 2, 3}, {0, 2, 3}}));
  // A backslash that is not last on its line is still a garbled index.
  expect_error(read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 \\ 2 3\n"), "mesh_parse_error");
}

TEST(obj_reader, GarbledTokenNamesTheLine) {
  std::string message =
      expect_error(read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 zero\nf 1 2 3\n"), "mesh_parse_error");
  EXPECT_NE(message.find("line 3"), std::string::npos) << message;
  EXPECT_NE(message.find("'zero'"), std::string::npos) << message;
  message =
      expect_error(read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x/1\n"), "mesh_parse_error");
  EXPECT_NE(message.find("line 4"), std::string::npos) << message;
  expect_error(read_obj_text("v 0 0 0\nf 1 //2 1\n"), "mesh_parse_error");
}

// OBJ announces no counts, so a cut file is caught only where a line is left incomplete (or a
// face then refers to vertices that never came).
TEST(obj_reader, TruncatedFile) {
  std::string full = to_obj(cube());
  std::string message =
      expect_error(read_obj_text(full.substr(0, full.find("v 1 1 1") + 5)), "mesh_parse_error");
  EXPECT_NE(message.find("three coordinates"), std::string::npos) << message;
  std::string faces_first = "f 1 2 3\nv 0 0 0\nv 1 0 0\n";
  expect_error(read_obj_text(faces_first), "mesh_index_out_of_range");
}

TEST(obj_reader, NonFiniteCoordinateNamesTheVertex) {
  std::string message = expect_error(read_obj_text("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"),
                                     "mesh_coordinates_not_finite");
  EXPECT_NE(message.find("vertex 1"), std::string::npos) << message;
}

TEST(obj_reader, IndicesOutOfRange) {
  std::string message = expect_error(read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"),
                                     "mesh_index_out_of_range");
  EXPECT_NE(message.find("face 0"), std::string::npos) << message;
  EXPECT_NE(message.find("vertex 3"), std::string::npos) << message;
  message = expect_error(read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"),
                         "mesh_index_out_of_range");
  EXPECT_NE(message.find("index 0"), std::string::npos) << message;
  message = expect_error(read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"),
                         "mesh_index_out_of_range");
  EXPECT_NE(message.find("-4"), std::string::npos) << message;
}

TEST(obj_reader, NoVerticesIsEmpty) {
  expect_error(read_obj_text("# nothing\n\n"), "mesh_empty");
  expect_error(read_obj_text("g group\nusemtl x\n"), "mesh_empty");
}

TEST(obj_reader, CapsAreEnforced) {
  ReadOptions small;
  small.max_vertices = 7;
  std::string message =
      expect_error(read_obj_text(to_obj(cube()), small), "mesh_too_many_vertices");
  EXPECT_NE(message.find("cap of 7"), std::string::npos) << message;
  small = {};
  small.max_faces = 3;
  expect_error(read_obj_text(to_obj(cube()), small), "mesh_too_many_faces");
}

TEST(obj_reader, ReadsAFile) {
  Result<PolygonSoup> soup = read_mesh_file(write_temp_file("octa.obj", to_obj(octahedron())));
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  EXPECT_EQ(soup->faces, octahedron().faces);
}

}  // namespace
}  // namespace reebdex
