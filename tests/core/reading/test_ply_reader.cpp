// PLY reading in all three encodings: x, y, z of any scalar type, the face list under either
// name with any count and index types, every other property and element skipped.
#include <chrono>

#include "core/reading/mesh_reader.h"
#include "support/io_test_meshes.h"

namespace reebdex {
namespace {

using namespace io_test;

enum class Encoding { ascii, little_endian, big_endian };

const char* format_line(Encoding encoding) {
  switch (encoding) {
    case Encoding::ascii:
      return "format ascii 1.0\n";
    case Encoding::little_endian:
      return "format binary_little_endian 1.0\n";
    case Encoding::big_endian:
      return "format binary_big_endian 1.0\n";
  }
  return "";
}

// Writes values in the body in the file's encoding, by PLY type name.
class PlyBody {
 public:
  explicit PlyBody(Encoding encoding) : encoding_(encoding) {}

  void value(const std::string& type, double x) {
    if (encoding_ == Encoding::ascii) {
      char text[40];
      std::snprintf(text, sizeof text, "%.17g ", x);
      bytes_ += text;
      return;
    }
    bool big = encoding_ == Encoding::big_endian;
    if (type == "char" || type == "int8")
      put<std::int8_t>(bytes_, static_cast<std::int8_t>(x), big);
    if (type == "uchar" || type == "uint8")
      put<std::uint8_t>(bytes_, static_cast<std::uint8_t>(x), big);
    if (type == "short" || type == "int16")
      put<std::int16_t>(bytes_, static_cast<std::int16_t>(x), big);
    if (type == "ushort" || type == "uint16")
      put<std::uint16_t>(bytes_, static_cast<std::uint16_t>(x), big);
    if (type == "int" || type == "int32")
      put<std::int32_t>(bytes_, static_cast<std::int32_t>(x), big);
    if (type == "uint" || type == "uint32")
      put<std::uint32_t>(bytes_, static_cast<std::uint32_t>(x), big);
    if (type == "float" || type == "float32") put<float>(bytes_, static_cast<float>(x), big);
    if (type == "double" || type == "float64") put<double>(bytes_, x, big);
  }
  void end_record() {
    if (encoding_ == Encoding::ascii) bytes_ += '\n';
  }
  const std::string& bytes() const { return bytes_; }

 private:
  Encoding encoding_;
  std::string bytes_;
};

// A mesh with the usual clutter: normals and colours per vertex, a list of texture coordinates
// and a colour per face, a "material" element with a list before the faces and edges after them.
std::string cluttered_ply(const SampleMesh& mesh, Encoding encoding,
                          const std::string& coordinate_type = "float",
                          const std::string& list_types = "uchar int",
                          const std::string& list_name = "vertex_indices") {
  std::string header = "ply\n";
  header += format_line(encoding);
  header += "comment written by the reebdex tests\nobj_info nothing\n";
  header += "element vertex " + std::to_string(mesh.positions.size()) + "\n";
  header += "property " + coordinate_type + " x\nproperty float nx\n";
  header += "property " + coordinate_type + " y\nproperty " + coordinate_type + " z\n";
  header += "property uchar red\nproperty double quality\n";
  header += "element material 2\nproperty list uchar float coefficients\nproperty int id\n";
  header += "element face " + std::to_string(mesh.faces.size()) + "\n";
  header += "property list uchar float texcoord\n";
  header += "property list " + list_types + " " + list_name + "\n";
  header += "property uchar red\n";
  header += "element edge 1\nproperty int vertex1\nproperty int vertex2\nproperty float weight\n";
  header += "end_header\n";
  std::string count_type = list_types.substr(0, list_types.find(' '));
  std::string index_type = list_types.substr(list_types.find(' ') + 1);
  PlyBody body(encoding);
  for (Vec3 p : mesh.positions) {
    body.value(coordinate_type, p.x), body.value("float", 0.5), body.value(coordinate_type, p.y);
    body.value(coordinate_type, p.z), body.value("uchar", 200), body.value("double", -1.25);
    body.end_record();
  }
  for (int m = 0; m < 2; ++m) {
    body.value("uchar", 3), body.value("float", 1), body.value("float", 2), body.value("float", 3);
    body.value("int", m);
    body.end_record();
  }
  for (const auto& face : mesh.faces) {
    body.value("uchar", 2), body.value("float", 0.25), body.value("float", 0.75);
    body.value(count_type, static_cast<double>(face.size()));
    for (std::int64_t v : face) body.value(index_type, static_cast<double>(v));
    body.value("uchar", 7);
    body.end_record();
  }
  body.value("int", 0), body.value("int", 1), body.value("float", 0.5);
  body.end_record();
  return header + body.bytes();
}

Result<PolygonSoup> read_ply_bytes(std::string_view bytes, const ReadOptions& options = {}) {
  return read_mesh(bytes, MeshFormat::ply, options);
}

constexpr Encoding kEncodings[] = {Encoding::ascii, Encoding::little_endian, Encoding::big_endian};

TEST(ply_reader, ReadsEveryEncodingAndSkipsOtherPropertiesAndElements) {
  for (Encoding encoding : kEncodings) {
    for (const SampleMesh& mesh : {tetrahedron(), cube(), octahedron()}) {
      Result<PolygonSoup> soup = read_ply_bytes(cluttered_ply(mesh, encoding));
      ASSERT_TRUE(soup.ok()) << static_cast<int>(encoding) << ": " << soup.error().message;
      expect_same_positions(soup->positions, mesh.positions);
      EXPECT_EQ(soup->faces, mesh.faces) << static_cast<int>(encoding);
    }
  }
}

TEST(ply_reader, AnyScalarTypeForCoordinatesAndIndices) {
  SampleMesh tetra = tetrahedron();
  for (tetra.positions[3].z = 3; const char* type : {"double", "float64", "float32", "int", "int16",
                                                     "short", "uchar", "int8", "uint32"}) {
    for (Encoding encoding : kEncodings) {
      for (const char* lists :
           {"uchar int", "int uint", "ushort ushort", "uint8 int32", "char char"}) {
        Result<PolygonSoup> soup =
            read_ply_bytes(cluttered_ply(tetra, encoding, type, lists, "vertex_index"));
        ASSERT_TRUE(soup.ok()) << type << " " << lists << ": " << soup.error().message;
        expect_same_positions(soup->positions, tetra.positions);
        EXPECT_EQ(soup->faces, tetra.faces) << type << " " << lists;
      }
    }
  }
}

TEST(ply_reader, CrLfHeader) {
  std::string text =
      "ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty float x\r\nproperty float y\r\n"
      "property float z\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\n"
      "end_header\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n";
  Result<PolygonSoup> soup = read_ply_bytes(text);
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  EXPECT_EQ(soup->faces, (std::vector<std::vector<std::int64_t>>{{0, 1, 2}}));
}

TEST(ply_reader, TruncatedInEveryEncoding) {
  for (Encoding encoding : kEncodings) {
    std::string full = cluttered_ply(cube(), encoding);
    std::size_t body = full.find("end_header\n") + 11;
    for (std::size_t cut : {body + 10, full.size() - (full.size() - body) / 2, full.size() - 8}) {
      Result<PolygonSoup> soup = read_ply_bytes(full.substr(0, cut));
      EXPECT_FALSE(soup.ok()) << static_cast<int>(encoding) << " cut at " << cut;
      if (!soup.ok()) {
        EXPECT_EQ(soup.error().code, "mesh_truncated") << soup.error().message;
      }
    }
    expect_error(read_ply_bytes(full.substr(0, body - 5)), "mesh_truncated");  // no end_header
  }
}

TEST(ply_reader, HeaderAnnouncingTenMillionVerticesFailsFast) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 10000000\nproperty float x\n"
      "property float y\nproperty float z\nelement face 0\n"
      "property list uchar int vertex_indices\nend_header\n";
  auto start = std::chrono::steady_clock::now();
  std::string message = expect_error(read_ply_bytes(header + "abc"), "mesh_too_many_vertices");
  EXPECT_NE(message.find("10000000"), std::string::npos) << message;
  ReadOptions generous;
  generous.max_vertices = 50'000'000;
  expect_error(read_ply_bytes(header + "abc", generous), "mesh_truncated");
  std::string edges =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nelement edge 9000000000000000000\nproperty int a\n"
      "end_header\n0 0 0\n";
  expect_error(read_ply_bytes(edges), "mesh_truncated");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(100));
}

// Found by fuzz_ply_reader: an element declared without properties has records of no bytes, so
// no size check bounds its count; an ASCII reader that skipped it record by record looped for
// as long as the count said (here 4e9 times, and up to 9e18 times).
TEST(ply_reader, ElementWithoutPropertiesIsSkippedAtOnce) {
  const std::string tetra = cluttered_ply(tetrahedron(), Encoding::ascii);
  const std::size_t header_end = tetra.find("end_header\n");
  for (const char* count : {"4000000000", "9223372036854775807"}) {
    const std::string text =
        tetra.substr(0, header_end) + "element nothing " + count + "\n" + tetra.substr(header_end);
    const auto start = std::chrono::steady_clock::now();
    Result<PolygonSoup> soup = read_ply_bytes(text);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(100)) << count;
    ASSERT_TRUE(soup.ok()) << soup.error().message;
    EXPECT_EQ(soup->faces, tetrahedron().faces);
  }
}

// Found reading ply_reader for the fuzzing work: a second "vertex" or "face" element escaped the
// caps, which were checked on the first only, and replaced what the first had read.
TEST(ply_reader, SecondVertexOrFaceElementIsAnError) {
  const std::string tetra = cluttered_ply(tetrahedron(), Encoding::ascii);
  const std::size_t header_end = tetra.find("end_header\n");
  const std::string extra_faces = "element face 6\nproperty list uchar int vertex_indices\n";
  const std::string extra_vertices =
      "element vertex 1\nproperty float x\nproperty float y\n"
      "property float z\n";
  for (const std::string& extra : {extra_faces, extra_vertices}) {
    std::string records = "0 0 0\n";
    if (extra == extra_faces)
      for (int f = 0; f < 6; ++f) records = (f ? records : "") + "3 0 1 2\n";
    const std::string text =
        tetra.substr(0, header_end) + extra + tetra.substr(header_end) + records;
    // Without the check: six faces read under a cap of five, or the tetrahedron's four vertices
    // replaced by one.
    ReadOptions small;
    small.max_faces = 5;
    std::string message = expect_error(read_ply_bytes(text, small), "mesh_parse_error");
    EXPECT_NE(message.find("more than one"), std::string::npos) << message;
  }
}

TEST(ply_reader, GarbledTokenNamesTheLine) {
  std::string text = cluttered_ply(tetrahedron(), Encoding::ascii);
  std::size_t body = text.find("end_header\n") + 11;
  std::string garbled =
      text.substr(0, body) + "0 0.5 0 zero" + text.substr(text.find(" 200", body));
  std::string message = expect_error(read_ply_bytes(garbled), "mesh_parse_error");
  EXPECT_NE(message.find("line 24"), std::string::npos) << message;
  EXPECT_NE(message.find("'zero'"), std::string::npos) << message;
  message = expect_error(read_ply_bytes("ply\nformat ascii 1.0\nelement vertex 1\n"
                                        "property quad x\nend_header\n"),
                         "mesh_parse_error");
  EXPECT_NE(message.find("line 4"), std::string::npos) << message;
  expect_error(read_ply_bytes("ply\nformat xml 1.0\nend_header\n"), "mesh_parse_error");
  expect_error(read_ply_bytes("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                              "end_header\n1\n"),
               "mesh_parse_error");  // no y and z
}

TEST(ply_reader, NonFiniteCoordinateNamesTheVertex) {
  SampleMesh tetra = tetrahedron();
  tetra.positions[2].y = std::nan("");
  for (Encoding encoding : kEncodings) {
    std::string message = expect_error(read_ply_bytes(cluttered_ply(tetra, encoding, "double")),
                                       "mesh_coordinates_not_finite");
    EXPECT_NE(message.find("vertex 2"), std::string::npos) << message;
  }
}

TEST(ply_reader, IndexOutOfRange) {
  SampleMesh tetra = tetrahedron();
  tetra.faces[3][1] = 4;
  for (Encoding encoding : kEncodings) {
    std::string message =
        expect_error(read_ply_bytes(cluttered_ply(tetra, encoding)), "mesh_index_out_of_range");
    EXPECT_NE(message.find("face 3"), std::string::npos) << message;
    EXPECT_NE(message.find("vertex 4"), std::string::npos) << message;
  }
}

TEST(ply_reader, NoVerticesIsEmpty) {
  expect_error(read_ply_bytes("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                              "property float y\nproperty float z\nend_header\n"),
               "mesh_empty");
  expect_error(read_ply_bytes("ply\nformat ascii 1.0\nend_header\n"), "mesh_empty");
}

TEST(ply_reader, CapsAreEnforced) {
  ReadOptions small;
  small.max_vertices = 7;
  std::string message = expect_error(
      read_ply_bytes(cluttered_ply(cube(), Encoding::big_endian), small), "mesh_too_many_vertices");
  EXPECT_NE(message.find("8 vertices"), std::string::npos) << message;
  EXPECT_NE(message.find("cap of 7"), std::string::npos) << message;
  small = {};
  small.max_faces = 5;
  expect_error(read_ply_bytes(cluttered_ply(cube(), Encoding::ascii), small),
               "mesh_too_many_faces");
}

TEST(ply_reader, ReadsAFile) {
  std::string path = write_temp_file("cube.ply", cluttered_ply(cube(), Encoding::little_endian));
  Result<PolygonSoup> soup = read_mesh_file(path);
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  EXPECT_EQ(soup->faces, cube().faces);
}

}  // namespace
}  // namespace reebdex
