// OFF reading, and what every format shares: format names, content sniffing, empty, unknown and
// unreadable files, caps and the refusal to allocate from an unchecked header.
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <new>
#include <thread>
#include <vector>

#include "core/reading/mesh_format.h"
#include "core/reading/mesh_reader.h"
#include "support/io_test_meshes.h"

// The largest single allocation made by this test executable, to prove that a header announcing
// millions of vertices does not make the reader reserve for them; and a limit above which
// allocations fail, to see std::bad_alloc turned into an error.
static std::atomic<std::size_t> largest_allocation{0};
static std::atomic<std::size_t> allocation_limit{SIZE_MAX};

// Not inlined, so that the compiler does not pair malloc with delete expressions and warn.
[[gnu::noinline]] void* operator new(std::size_t size) {
  std::size_t seen = largest_allocation.load(std::memory_order_relaxed);
  while (size > seen && !largest_allocation.compare_exchange_weak(seen, size)) {
  }
  if (size > allocation_limit.load(std::memory_order_relaxed)) throw std::bad_alloc();
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace reebdex {
namespace {

using namespace io_test;

Result<PolygonSoup> read_off_text(std::string_view text, const ReadOptions& options = {}) {
  return read_mesh(text, MeshFormat::off, options);
}

TEST(off_reader, ReadsTetrahedron) {
  SampleMesh tetra = tetrahedron();
  Result<PolygonSoup> soup = read_off_text(to_off(tetra));
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  expect_same_positions(soup->positions, tetra.positions);
  EXPECT_EQ(soup->faces, tetra.faces);
}

TEST(off_reader, ReadsCubeQuadsAndOctahedron) {
  for (const SampleMesh& mesh : {cube(), octahedron()}) {
    Result<PolygonSoup> soup = read_off_text(to_off(mesh));
    ASSERT_TRUE(soup.ok()) << soup.error().message;
    expect_same_positions(soup->positions, mesh.positions);
    EXPECT_EQ(soup->faces, mesh.faces);
  }
}

TEST(off_reader, CountsOnTheHeaderLineCommentsAndBlankLines) {
  Result<PolygonSoup> soup = read_off_text(
      "# made by hand\n"
      "OFF 4 2 0   # counts on the keyword line\n"
      "\n"
      "0 0 0\n"
      "1.5e0 0 0 # trailing comment\n"
      "# a comment between vertices\n"
      "0 +2 0\n"
      "0 0 -3.25\n"
      "3 0 1 2\n"
      "\n"
      "3 0 2 3");  // no final line end
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  ASSERT_EQ(soup->positions.size(), 4u);
  EXPECT_DOUBLE_EQ(soup->positions[1].x, 1.5);
  EXPECT_DOUBLE_EQ(soup->positions[2].y, 2);
  EXPECT_DOUBLE_EQ(soup->positions[3].z, -3.25);
  EXPECT_EQ(soup->faces, (std::vector<std::vector<std::int64_t>>{{0, 1, 2}, {0, 2, 3}}));
}

TEST(off_reader, SkipsVertexAndFaceColoursNormalsAndTextureCoordinates) {
  const std::string body =
      "4 2 0\n"
      "0 0 0  0.1 0.2 0.3 1\n"
      "1 0 0  255 0 0 255\n"
      "0 1 0  0 1 0\n"
      "0 0 1  1\n"
      "3 0 1 2  255 0 0\n"
      "3 0 2 3  0.5 0.5 0.5 1\n";
  for (const char* keyword : {"COFF", "NOFF", "STOFF", "CNOFF", "OFF"}) {
    Result<PolygonSoup> soup = read_off_text(std::string(keyword) + "\n" + body);
    ASSERT_TRUE(soup.ok()) << keyword << ": " << soup.error().message;
    ASSERT_EQ(soup->positions.size(), 4u) << keyword;
    EXPECT_DOUBLE_EQ(soup->positions[1].x, 1) << keyword;
    EXPECT_DOUBLE_EQ(soup->positions[3].z, 1) << keyword;
    EXPECT_EQ(soup->faces[1], (std::vector<std::int64_t>{0, 2, 3})) << keyword;
  }
}

TEST(off_reader, ReadsBinaryOff) {
  SampleMesh tetra = tetrahedron();
  std::string bytes = "OFF BINARY\n";
  put<std::int32_t>(bytes, 4, true), put<std::int32_t>(bytes, 4, true);
  put<std::int32_t>(bytes, 0, true);
  for (Vec3 p : tetra.positions)
    for (double c : {p.x, p.y, p.z}) put<float>(bytes, static_cast<float>(c), true);
  for (const auto& face : tetra.faces) {
    put<std::int32_t>(bytes, 3, true);
    for (std::int64_t v : face) put<std::int32_t>(bytes, static_cast<std::int32_t>(v), true);
    put<std::int32_t>(bytes, 0, true);  // no colour
  }
  Result<PolygonSoup> soup = read_off_text(bytes);
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  expect_same_positions(soup->positions, tetra.positions);
  EXPECT_EQ(soup->faces, tetra.faces);
}

TEST(off_reader, TruncatedVerticesOrFaces) {
  std::string full = to_off(cube());
  std::string message =
      expect_error(read_off_text(full.substr(0, full.find("1 1 1"))), "mesh_truncated");
  EXPECT_NE(message.find("8 vertices"), std::string::npos) << message;
  message = expect_error(read_off_text(full.substr(0, full.size() - 4)), "mesh_truncated");
  EXPECT_NE(message.find("face 5 of 6"), std::string::npos) << message;
  expect_error(read_off_text("OFF\n"), "mesh_truncated");
  expect_error(read_off_text("OFF\n8\n"), "mesh_truncated");
}

TEST(off_reader, GarbledTokenNamesTheLine) {
  std::string message =
      expect_error(read_off_text("OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n"), "mesh_parse_error");
  EXPECT_NE(message.find("line 4"), std::string::npos) << message;
  EXPECT_NE(message.find("'x'"), std::string::npos) << message;
  message = expect_error(read_off_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 two\n"),
                         "mesh_parse_error");
  EXPECT_NE(message.find("line 6"), std::string::npos) << message;
  expect_error(read_off_text("OFF\nthree 1 0\n"), "mesh_parse_error");
  expect_error(read_off_text("HELLO\n"), "mesh_parse_error");
  expect_error(read_off_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n"), "mesh_parse_error");
}

TEST(off_reader, NonFiniteCoordinateNamesTheVertex) {
  for (const char* bad : {"nan", "inf", "-inf", "1e999"}) {
    std::string text = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 " + std::string(bad) + " 0\n3 0 1 2\n";
    std::string message = expect_error(read_off_text(text), "mesh_coordinates_not_finite");
    EXPECT_NE(message.find("vertex 2"), std::string::npos) << message;
  }
}

TEST(off_reader, IndexOutOfRangeNamesFaceAndIndex) {
  std::string message =
      expect_error(read_off_text("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"),
                   "mesh_index_out_of_range");
  EXPECT_NE(message.find("face 1"), std::string::npos) << message;
  EXPECT_NE(message.find("vertex 3"), std::string::npos) << message;
  message = expect_error(read_off_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"),
                         "mesh_index_out_of_range");
  EXPECT_NE(message.find("-1"), std::string::npos) << message;
}

TEST(off_reader, HeaderAnnouncingTenMillionVerticesFailsFast) {
  const std::string text = "OFF\n10000000 20000000 0\n0 0 0\n";
  largest_allocation = 0;
  auto start = std::chrono::steady_clock::now();
  std::string message = expect_error(read_off_text(text), "mesh_too_many_vertices");
  EXPECT_NE(message.find("10000000"), std::string::npos) << message;
  EXPECT_NE(message.find("2000000"), std::string::npos) << message;
  // With a cap that allows it, the bytes that follow cannot hold it.
  ReadOptions generous;
  generous.max_vertices = 50'000'000;
  generous.max_faces = 50'000'000;
  expect_error(read_off_text(text, generous), "mesh_truncated");
  expect_error(read_off_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3000000000 0 1 2\n", generous),
               "mesh_truncated");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(100));
  EXPECT_LT(largest_allocation.load(), std::size_t{1} << 20) << "allocated from the header";
}

TEST(off_reader, RunningOutOfMemoryIsAnError) {
  std::string text = "OFF\n1000 1 0\n";
  for (int i = 0; i < 1000; ++i) text += "0 0 " + std::to_string(i) + "\n";
  text += "3 0 1 2\n";
  allocation_limit = 4096;  // the 1000 positions need 24 kB
  Result<PolygonSoup> soup = read_off_text(text);
  allocation_limit = SIZE_MAX;
  expect_error(soup, "out_of_memory");
}

TEST(off_reader, ConfiguredCapsAreEnforced) {
  ReadOptions small;
  small.max_vertices = 5;
  std::string message =
      expect_error(read_off_text(to_off(cube()), small), "mesh_too_many_vertices");
  EXPECT_NE(message.find("8 vertices"), std::string::npos) << message;
  EXPECT_NE(message.find("cap of 5"), std::string::npos) << message;
  small = {};
  small.max_faces = 5;
  expect_error(read_off_text(to_off(cube()), small), "mesh_too_many_faces");
}

TEST(off_reader, NoVerticesIsEmpty) {
  expect_error(read_off_text("OFF\n0 0 0\n"), "mesh_empty");
  expect_error(read_off_text("# only a comment\n\n"), "mesh_empty");
}

TEST(mesh_reader, FormatFromNameOrExtension) {
  EXPECT_EQ(mesh_format_from_name(".off"), MeshFormat::off);
  EXPECT_EQ(mesh_format_from_name("off"), MeshFormat::off);
  EXPECT_EQ(mesh_format_from_name("x/y.OFF"), MeshFormat::off);
  EXPECT_EQ(mesh_format_from_name("C:\\meshes\\bunny.Obj"), MeshFormat::obj);
  EXPECT_EQ(mesh_format_from_name("a.b/scan.ply"), MeshFormat::ply);
  EXPECT_EQ(mesh_format_from_name("part.STL"), MeshFormat::stl);
  EXPECT_EQ(mesh_format_from_name("notes.txt"), MeshFormat::unknown);
  EXPECT_EQ(mesh_format_from_name("dir.off/noext"), MeshFormat::unknown);
  EXPECT_EQ(mesh_format_from_name(""), MeshFormat::unknown);
  EXPECT_STREQ(mesh_format_name(MeshFormat::off), "off");
  EXPECT_STREQ(mesh_format_name(MeshFormat::obj), "obj");
  EXPECT_STREQ(mesh_format_name(MeshFormat::ply), "ply");
  EXPECT_STREQ(mesh_format_name(MeshFormat::stl), "stl");
  EXPECT_STREQ(mesh_format_name(MeshFormat::unknown), "unknown");
}

TEST(mesh_reader, SniffsTheFormatOfFilesWithoutKnownExtension) {
  EXPECT_EQ(sniff_mesh_format("# comment\nCOFF\n3 1 0\n"), MeshFormat::off);
  EXPECT_EQ(sniff_mesh_format("NOFF 3 1 0\n"), MeshFormat::off);
  EXPECT_EQ(sniff_mesh_format("ply\nformat ascii 1.0\n"), MeshFormat::ply);
  EXPECT_EQ(sniff_mesh_format("solid x\n facet normal 0 0 1\n"), MeshFormat::stl);
  EXPECT_EQ(sniff_mesh_format("# obj\nmtllib a.mtl\nv 0 0 0\n"), MeshFormat::obj);
  std::string binary_stl(80, ' ');
  binary_stl.replace(0, 5, "solid");
  put<std::uint32_t>(binary_stl, 1);
  binary_stl += std::string(50, '\0');
  EXPECT_EQ(sniff_mesh_format(binary_stl), MeshFormat::stl);
  EXPECT_EQ(sniff_mesh_format("hello world\n"), MeshFormat::unknown);

  std::string path = write_temp_file("tetra.mesh", to_off(tetrahedron()));
  Result<PolygonSoup> soup = read_mesh_file(path);
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  EXPECT_EQ(soup->faces.size(), 4u);
}

TEST(mesh_reader, UnknownFormat) {
  expect_error(read_mesh("hello world\n", MeshFormat::unknown), "mesh_format_unknown");
  expect_error(read_mesh_file(write_temp_file("notes.txt", "just some text\n")),
               "mesh_format_unknown");
}

TEST(mesh_reader, EmptyFiles) {
  for (MeshFormat format :
       {MeshFormat::off, MeshFormat::obj, MeshFormat::ply, MeshFormat::stl, MeshFormat::unknown}) {
    expect_error(read_mesh("", format), "mesh_empty");
    expect_error(read_mesh(" \n\t\r\n", format), "mesh_empty");
  }
  expect_error(read_mesh_file(write_temp_file("empty.off", "")), "mesh_empty");
  expect_error(read_mesh_file(write_temp_file("comments.obj", "# nothing\n# here\n")),
               "mesh_empty");
}

TEST(mesh_reader, UnreadableFileIsAnIoError) {
  expect_error(read_mesh_file("/nonexistent/dir/mesh.off"), "io_error");
  expect_error(read_mesh_file(::testing::TempDir()), "io_error");  // a directory
}

// No shared state (unlike OpenMesh's singleton readers): threads read at once.
TEST(mesh_reader, ReadsConcurrently) {
  std::string text = to_off(octahedron());
  std::vector<std::thread> threads;
  std::atomic<int> good{0};
  for (int i = 0; i < 8; ++i)
    threads.emplace_back([&] {
      for (int k = 0; k < 200; ++k) {
        Result<PolygonSoup> soup = read_mesh(text, MeshFormat::unknown);
        good += soup.ok() && soup->faces == octahedron().faces ? 1 : 0;
      }
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(good.load(), 8 * 200);
}

TEST(mesh_reader, ReadsAFileByItsExtension) {
  std::string path = write_temp_file("cube.OFF", to_off(cube()));
  Result<PolygonSoup> soup = read_mesh_file(path);
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  EXPECT_EQ(soup->positions.size(), 8u);
  EXPECT_EQ(soup->faces.size(), 6u);
}

}  // namespace
}  // namespace reebdex
