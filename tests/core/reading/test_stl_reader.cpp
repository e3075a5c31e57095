// STL reading, ASCII and binary (also binary files whose header starts with "solid"): three new
// positions per triangle, which cleaning then merges.
#include "core/cleaning/mesh_cleaning.h"
#include "core/reading/mesh_reader.h"
#include "support/io_test_meshes.h"

namespace reebdex {
namespace {

using namespace io_test;

// Triangles of the sample (polygons fanned), as STL stores them.
std::vector<std::array<Vec3, 3>> triangles_of(const SampleMesh& mesh) {
  std::vector<std::array<Vec3, 3>> out;
  for (const auto& face : mesh.faces)
    for (std::size_t i = 1; i + 1 < face.size(); ++i)
      out.push_back(
          {mesh.positions[face[0]], mesh.positions[face[i]], mesh.positions[face[i + 1]]});
  return out;
}

std::string to_ascii_stl(const SampleMesh& mesh) {
  std::string out = "solid sample mesh\n";
  char line[160];
  for (const auto& t : triangles_of(mesh)) {
    Vec3 n = cross(t[1] - t[0], t[2] - t[0]);
    std::snprintf(line, sizeof line, "  facet normal %g %g %g\n    outer loop\n", n.x, n.y, n.z);
    out += line;
    for (Vec3 p : t) {
      std::snprintf(line, sizeof line, "      vertex %.9g %.9g %.9g\n", p.x, p.y, p.z);
      out += line;
    }
    out += "    endloop\n  endfacet\n";
  }
  return out + "endsolid sample mesh\n";
}

std::string to_binary_stl(const SampleMesh& mesh, const std::string& header_text = "binary") {
  std::string out = header_text;  // the 80-byte header, padded with NULs
  if (out.size() < 80) out.resize(80, '\0');
  auto triangles = triangles_of(mesh);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(triangles.size()));
  for (const auto& t : triangles) {
    for (int i = 0; i < 3; ++i) put<float>(out, 0);  // normal
    for (Vec3 p : t)
      for (double c : {p.x, p.y, p.z}) put<float>(out, static_cast<float>(c));
    put<std::uint16_t>(out, 0);
  }
  return out;
}

Result<PolygonSoup> read_stl_bytes(std::string_view bytes, const ReadOptions& options = {}) {
  return read_mesh(bytes, MeshFormat::stl, options);
}

void expect_triangle_soup(const Result<PolygonSoup>& soup, const SampleMesh& mesh) {
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  auto triangles = triangles_of(mesh);
  ASSERT_EQ(soup->faces.size(), triangles.size());
  ASSERT_EQ(soup->positions.size(), 3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    EXPECT_EQ(soup->faces[t],
              (std::vector<std::int64_t>{3 * std::int64_t(t), 3 * std::int64_t(t) + 1,
                                         3 * std::int64_t(t) + 2}));
    for (int k = 0; k < 3; ++k) {
      EXPECT_DOUBLE_EQ(soup->positions[3 * t + k].x, triangles[t][k].x);
      EXPECT_DOUBLE_EQ(soup->positions[3 * t + k].y, triangles[t][k].y);
      EXPECT_DOUBLE_EQ(soup->positions[3 * t + k].z, triangles[t][k].z);
    }
  }
}

TEST(stl_reader, ReadsAsciiAndBinary) {
  for (const SampleMesh& mesh : {tetrahedron(), cube(), octahedron()}) {
    expect_triangle_soup(read_stl_bytes(to_ascii_stl(mesh)), mesh);
    expect_triangle_soup(read_stl_bytes(to_binary_stl(mesh)), mesh);
  }
}

TEST(stl_reader, BinaryWhoseHeaderStartsWithSolid) {
  std::string bytes = to_binary_stl(octahedron(), "solid octahedron exported as binary");
  expect_triangle_soup(read_stl_bytes(bytes), octahedron());
  std::string spaces = to_binary_stl(tetrahedron(), std::string("solid").append(75, ' '));
  expect_triangle_soup(read_stl_bytes(spaces), tetrahedron());
  expect_triangle_soup(read_mesh_file(write_temp_file("octa_solid.stl", bytes)), octahedron());
  expect_triangle_soup(read_mesh_file(write_temp_file("octa_solid.bin", bytes)), octahedron());
}

TEST(stl_reader, AsciiVariants) {
  Result<PolygonSoup> soup = read_stl_bytes(
      "SOLID\r\nFACET NORMAL 0 0 1\r\nOUTER LOOP\r\nVERTEX 0 0 0\r\nVERTEX 1 0 0\r\n"
      "VERTEX 0 1 0\r\nENDLOOP\r\nENDFACET\r\nENDSOLID\r\n"
      "solid second\nfacet normal nan nan nan outer loop vertex 0 0 0 vertex 0 1 0 vertex 0 0 1 "
      "endloop endfacet\n");  // a second solid, one line, no endsolid
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  EXPECT_EQ(soup->faces.size(), 2u);
  EXPECT_DOUBLE_EQ(soup->positions[5].z, 1);
  expect_triangle_soup(read_mesh_file(write_temp_file("cube.txt", to_ascii_stl(cube()))), cube());
}

TEST(stl_reader, CleaningMergesTheRepeatedVertices) {
  for (const std::string& bytes : {to_ascii_stl(octahedron()), to_binary_stl(octahedron())}) {
    Result<PolygonSoup> soup = read_stl_bytes(bytes);
    ASSERT_TRUE(soup.ok()) << soup.error().message;
    Result<CleanMesh> clean = clean_mesh(*soup);
    ASSERT_TRUE(clean.ok()) << clean.error().message;
    EXPECT_EQ(clean->mesh.vertex_count(), 6);
    EXPECT_EQ(clean->mesh.triangle_count(), 8);
    EXPECT_EQ(clean->genus, 0);
    ASSERT_EQ(clean->repairs.size(), 1u);
    EXPECT_EQ(clean->repairs[0].kind, "merged_duplicate_vertices");
    EXPECT_EQ(clean->repairs[0].count, 24 - 6);
  }
}

TEST(stl_reader, Truncated) {
  std::string binary = to_binary_stl(cube());
  for (std::size_t cut :
       {std::size_t{40}, std::size_t{84}, std::size_t{84 + 49}, binary.size() - 1})
    expect_error(read_stl_bytes(binary.substr(0, cut)), "mesh_truncated");
  std::string solid_binary = to_binary_stl(cube(), "solid but binary");
  expect_error(read_stl_bytes(solid_binary.substr(0, solid_binary.size() - 10)), "mesh_truncated");
  std::string ascii = to_ascii_stl(cube());
  std::string message = expect_error(
      read_stl_bytes(ascii.substr(0, ascii.find("endloop", ascii.size() / 2))), "mesh_truncated");
  EXPECT_NE(message.find("facet"), std::string::npos) << message;
}

// A cut anywhere inside a facet, in the middle of a token included, is truncation, not a
// garbled token: nothing follows the cut.
TEST(stl_reader, AsciiCutInsideAFacetIsTruncated) {
  const std::string ascii = to_ascii_stl(tetrahedron());
  const std::size_t first = ascii.find("facet"), last = ascii.rfind("endfacet");
  for (std::size_t cut = first + 1; cut < last + 7; ++cut) {
    const std::string kept = ascii.substr(0, cut);
    const std::string trimmed = kept.substr(0, kept.find_last_not_of(" \n") + 1);
    if (trimmed.ends_with("endfacet")) continue;  // whole facets: a smaller valid file
    const auto soup = read_stl_bytes(kept);
    ASSERT_FALSE(soup.ok()) << cut;
    EXPECT_EQ(soup.error().code, "mesh_truncated") << cut << ": " << soup.error().message;
  }
}

TEST(stl_reader, GarbledTokenNamesTheLine) {
  std::string ascii = to_ascii_stl(tetrahedron());
  std::size_t at = ascii.find("vertex", ascii.find("vertex") + 1);
  std::string garbled =
      ascii.substr(0, at) + "vertex 1 0 O\n" + ascii.substr(ascii.find('\n', at) + 1);
  std::string message = expect_error(read_stl_bytes(garbled), "mesh_parse_error");
  EXPECT_NE(message.find("line 5"), std::string::npos) << message;
  EXPECT_NE(message.find("'O'"), std::string::npos) << message;
  expect_error(read_stl_bytes("solid x\nfacet normal 0 0 1\ninner loop\n"), "mesh_parse_error");
  expect_error(read_stl_bytes("solid x\nfacets\n"), "mesh_parse_error");
}

TEST(stl_reader, NonFiniteCoordinateNamesTheVertex) {
  SampleMesh tetra = tetrahedron();
  tetra.positions[3].x = std::numeric_limits<double>::infinity();
  std::string message =
      expect_error(read_stl_bytes(to_binary_stl(tetra)), "mesh_coordinates_not_finite");
  EXPECT_NE(message.find("vertex 5"), std::string::npos) << message;  // triangle 1, corner 2
  message = expect_error(read_stl_bytes(to_ascii_stl(tetra)), "mesh_coordinates_not_finite");
  EXPECT_NE(message.find("vertex 5"), std::string::npos) << message;
}

TEST(stl_reader, NoTrianglesIsEmpty) {
  expect_error(read_stl_bytes("solid empty\nendsolid empty\n"), "mesh_empty");
  expect_error(read_stl_bytes(to_binary_stl(SampleMesh{})), "mesh_empty");
}

TEST(stl_reader, CapsAreEnforced) {
  ReadOptions small;
  small.max_vertices = 20;  // a cube's 12 triangles bring 36 positions
  for (const std::string& bytes : {to_ascii_stl(cube()), to_binary_stl(cube())}) {
    std::string message = expect_error(read_stl_bytes(bytes, small), "mesh_too_many_vertices");
    EXPECT_NE(message.find("cap of 20"), std::string::npos) << message;
  }
  std::string huge = to_binary_stl(SampleMesh{});
  huge.replace(80, 4, std::string("\x80\x96\x98\x00", 4));  // 10 million triangles, no data
  expect_error(read_stl_bytes(huge), "mesh_too_many_vertices");
  ReadOptions generous;
  generous.max_vertices = 50'000'000;
  generous.max_faces = 50'000'000;
  expect_error(read_stl_bytes(huge, generous), "mesh_truncated");
}

}  // namespace
}  // namespace reebdex
