// Cleaning: every repair on a small case with a known answer, every refusal with its code, then
// the real meshes of CGAL's demo data and the TOSCA benchmark.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <utility>

#include "core/cleaning/mesh_cleaning.h"
#include "core/reading/mesh_reader.h"
#include "support/io_test_meshes.h"
#include "support/mesh_encodings.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

using namespace io_test;

CleanMesh clean_ok(const PolygonSoup& soup, const CleanOptions& options = {}) {
  Result<CleanMesh> clean = clean_mesh(soup, options);
  EXPECT_TRUE(clean.ok()) << clean.error().code << ": " << clean.error().message;
  return clean.ok() ? std::move(clean).value() : CleanMesh{};
}

const Repair* find_repair(const CleanMesh& clean, const std::string& kind) {
  for (const Repair& repair : clean.repairs)
    if (repair.kind == kind) return &repair;
  return nullptr;
}

std::string repair_list(const CleanMesh& clean) {
  std::string out;
  for (const Repair& r : clean.repairs)
    out += r.kind + " " + std::to_string(r.count) + ": " + r.message + "\n";
  return out;
}

void expect_only_repair(const CleanMesh& clean, const std::string& kind, int count) {
  ASSERT_EQ(clean.repairs.size(), 1u) << repair_list(clean);
  EXPECT_EQ(clean.repairs[0].kind, kind);
  EXPECT_EQ(clean.repairs[0].count, count) << clean.repairs[0].message;
}

// Every directed edge once, its reverse once: closed and consistently oriented. Every vertex
// used, and its faces form one cycle (checked through V - E + F against the genus).
void expect_closed_oriented_manifold(const CleanMesh& clean) {
  const TriangleMesh& mesh = clean.mesh;
  std::map<std::pair<int, int>, int> directed;
  std::vector<int> used(mesh.vertex_count(), 0);
  for (const Triangle& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) {
      ++directed[{t[i], t[(i + 1) % 3]}];
      used[t[i]] = 1;
      ASSERT_NE(t[i], t[(i + 1) % 3]);
    }
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << edge.first << "->" << edge.second;
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << edge.first << "->" << edge.second;
  }
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0) << "unreferenced vertices";
  int edges = static_cast<int>(directed.size()) / 2;
  EXPECT_EQ(clean.euler_characteristic, mesh.vertex_count() - edges + mesh.triangle_count());
  EXPECT_EQ(clean.genus, (2 - clean.euler_characteristic) / 2);
}

double signed_volume(const TriangleMesh& mesh) {
  double volume = 0;
  for (const Triangle& t : mesh.triangles)
    volume += dot(mesh.positions[t[0]], cross(mesh.positions[t[1]], mesh.positions[t[2]])) / 6;
  return volume;
}

SampleMesh shifted(SampleMesh mesh, Vec3 by) {
  for (Vec3& p : mesh.positions) p = p + by;
  return mesh;
}

// Both meshes in one soup, a's vertices first.
SampleMesh joined(const SampleMesh& a, const SampleMesh& b) {
  SampleMesh out = a;
  const auto offset = static_cast<std::int64_t>(a.positions.size());
  out.positions.insert(out.positions.end(), b.positions.begin(), b.positions.end());
  for (auto face : b.faces) {
    for (std::int64_t& v : face) v += offset;
    out.faces.push_back(face);
  }
  return out;
}

TEST(mesh_cleaning, ClosedTriangleMeshesPassUnchanged) {
  std::vector<PolygonSoup> soups = {soup_of(tetrahedron()), soup_of(octahedron()),
                                    testing::soup_of(shapes::icosphere(2))};
  for (const PolygonSoup& soup : soups) {
    CleanMesh clean = clean_ok(soup);
    EXPECT_TRUE(clean.repairs.empty()) << repair_list(clean);
    expect_same_positions(clean.mesh.positions, soup.positions);
    ASSERT_EQ(clean.mesh.triangles.size(), soup.faces.size());
    for (std::size_t t = 0; t < soup.faces.size(); ++t)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(clean.mesh.triangles[t][k], soup.faces[t][k]);
    EXPECT_EQ(clean.genus, 0);
    EXPECT_EQ(clean.euler_characteristic, 2);
    expect_closed_oriented_manifold(clean);
  }
}

TEST(mesh_cleaning, QuadsAreFanTriangulated) {
  CleanMesh clean = clean_ok(soup_of(cube()));
  expect_only_repair(clean, "triangulated_polygons", 6);
  EXPECT_EQ(clean.mesh.vertex_count(), 8);
  EXPECT_EQ(clean.mesh.triangle_count(), 12);
  EXPECT_EQ(clean.mesh.triangles[0], (Triangle{0, 3, 2}));
  EXPECT_EQ(clean.mesh.triangles[1], (Triangle{0, 2, 1}));
  EXPECT_NEAR(surface_area(clean.mesh), 6, 1e-12);
  EXPECT_EQ(clean.genus, 0);
  expect_closed_oriented_manifold(clean);
}

TEST(mesh_cleaning, CubeWithOneFaceMissingGetsItsHoleFilled) {
  SampleMesh open_cube = cube();
  open_cube.faces.erase(open_cube.faces.begin() + 1);  // the top, z = 1
  CleanMesh clean = clean_ok(soup_of(open_cube));
  ASSERT_EQ(clean.repairs.size(), 2u) << repair_list(clean);
  EXPECT_EQ(clean.repairs[0].kind, "triangulated_polygons");
  const Repair* filled = find_repair(clean, "filled_holes");
  ASSERT_NE(filled, nullptr);
  EXPECT_EQ(filled->count, 1);
  EXPECT_NE(filled->message.find("4 boundary edges"), std::string::npos) << filled->message;
  ASSERT_EQ(clean.mesh.vertex_count(), 9);
  EXPECT_EQ(clean.mesh.triangle_count(), 14);
  Vec3 centre = clean.mesh.positions[8];  // the new vertex comes after the input's
  EXPECT_DOUBLE_EQ(centre.x, 0.5);
  EXPECT_DOUBLE_EQ(centre.y, 0.5);
  EXPECT_DOUBLE_EQ(centre.z, 1);
  EXPECT_EQ(clean.genus, 0);
  EXPECT_NEAR(surface_area(clean.mesh), 6, 1e-12);
  EXPECT_NEAR(signed_volume(clean.mesh), 1, 1e-12);  // the cap faces outwards like the rest
  expect_closed_oriented_manifold(clean);
}

TEST(mesh_cleaning, OpeningsTooLargeToCapAreRefused) {
  SampleMesh box = cube();
  box.faces.erase(box.faces.begin(), box.faces.begin() + 2);  // bottom and top: two loops of 4
  expect_error(clean_mesh(soup_of(box)), "mesh_open");        // 16/(4 pi) = 1.27 > 0.3 * 4
  SampleMesh corner = cube();
  corner.faces.erase(corner.faces.begin() + 1, corner.faces.begin() + 3);  // top and front
  std::string message = expect_error(clean_mesh(soup_of(corner)), "mesh_open");
  EXPECT_NE(message.find("6 edges"), std::string::npos) << message;
  EXPECT_NE(message.find("perimeter 6"), std::string::npos) << message;
  CleanOptions lenient;
  lenient.max_hole_area_fraction = 1.0;  // 36/(4 pi) = 2.9 <= 4
  CleanMesh clean = clean_ok(soup_of(corner), lenient);
  EXPECT_EQ(find_repair(clean, "filled_holes")->count, 1);
  EXPECT_EQ(clean.genus, 0);
  expect_closed_oriented_manifold(clean);
  SampleMesh square = {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2, 3}}};
  expect_error(clean_mesh(soup_of(square)), "mesh_open");
}

TEST(mesh_cleaning, OnlyTheLargestComponentIsKept) {
  CleanMesh clean = clean_ok(soup_of(joined(tetrahedron(), shifted(tetrahedron(), {5, 0, 0}))));
  expect_only_repair(clean, "dropped_components", 1);
  EXPECT_NE(clean.repairs[0].message.find("of 2"), std::string::npos) << clean.repairs[0].message;
  expect_same_positions(clean.mesh.positions, tetrahedron().positions);  // a tie keeps the first
  EXPECT_EQ(clean.genus, 0);

  clean = clean_ok(soup_of(joined(shifted(tetrahedron(), {5, 0, 0}), octahedron())));
  expect_only_repair(clean, "dropped_components", 1);
  expect_same_positions(clean.mesh.positions, octahedron().positions);
  EXPECT_EQ(clean.mesh.triangle_count(), 8);
  expect_closed_oriented_manifold(clean);
}

TEST(mesh_cleaning, StlStyleDuplicateVerticesAreMerged) {
  SampleMesh octa = octahedron();
  PolygonSoup soup;
  for (const auto& face : octa.faces) {
    std::vector<std::int64_t> corners;
    for (std::int64_t v : face) {
      corners.push_back(static_cast<std::int64_t>(soup.positions.size()));
      soup.positions.push_back(octa.positions[v]);
    }
    soup.faces.push_back(corners);
  }
  CleanMesh clean = clean_ok(soup);
  expect_only_repair(clean, "merged_duplicate_vertices", 24 - 6);
  ASSERT_EQ(clean.mesh.vertex_count(), 6);
  EXPECT_EQ(clean.mesh.triangle_count(), 8);
  EXPECT_EQ(clean.genus, 0);
  expect_closed_oriented_manifold(clean);
  // Positions in the order of their first occurrence: 0, 2, 4, 1, 3, 5 of the octahedron.
  const int order[] = {0, 2, 4, 1, 3, 5};
  for (int i = 0; i < 6; ++i)
    EXPECT_DOUBLE_EQ(clean.mesh.positions[i].x, octa.positions[order[i]].x);
}

TEST(mesh_cleaning, MinusZeroMergesWithZero) {
  PolygonSoup soup = soup_of(tetrahedron());
  soup.positions.push_back({-0.0, 0, -0.0});  // vertex 0 again
  soup.faces[0][0] = 4;
  CleanMesh clean = clean_ok(soup);
  expect_only_repair(clean, "merged_duplicate_vertices", 1);
  EXPECT_EQ(clean.mesh.vertex_count(), 4);
}

TEST(mesh_cleaning, FlippedFacesAreReorientedKeepingTheMajority) {
  SampleMesh octa = octahedron();
  std::swap(octa.faces[3][1], octa.faces[3][2]);
  CleanMesh clean = clean_ok(soup_of(octa));
  expect_only_repair(clean, "reoriented_faces", 1);
  for (std::size_t t = 0; t < 8; ++t)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(clean.mesh.triangles[t][k], octahedron().faces[t][k]);
  EXPECT_GT(signed_volume(clean.mesh), 0);
  expect_closed_oriented_manifold(clean);

  SampleMesh mostly_inside_out = octahedron();
  for (int f = 0; f < 6; ++f)
    std::swap(mostly_inside_out.faces[f][1], mostly_inside_out.faces[f][2]);
  clean = clean_ok(soup_of(mostly_inside_out));
  expect_only_repair(clean, "reoriented_faces", 2);
  EXPECT_LT(signed_volume(clean.mesh), 0);
  expect_closed_oriented_manifold(clean);
}

TEST(mesh_cleaning, TorusHasGenusOne) {
  CleanMesh clean = clean_ok(testing::soup_of(shapes::uv_torus(24, 12, 2.0, 0.5)));
  EXPECT_TRUE(clean.repairs.empty()) << repair_list(clean);
  EXPECT_EQ(clean.genus, 1);
  EXPECT_EQ(clean.euler_characteristic, 0);
  expect_closed_oriented_manifold(clean);
}

TEST(mesh_cleaning, ThreeFacesOnOneEdgeAreNotManifold) {
  PolygonSoup soup = soup_of(tetrahedron());
  soup.positions.push_back({0.5, -1, 0.5});
  soup.faces.push_back({0, 1, 4});
  std::string message = expect_error(clean_mesh(soup), "mesh_not_manifold");
  EXPECT_NE(message.find("vertices 0 and 1"), std::string::npos) << message;
  EXPECT_NE(message.find("3 faces"), std::string::npos) << message;
}

TEST(mesh_cleaning, MoebiusStripIsNotOrientable) {
  PolygonSoup strip;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    double a = 2 * M_PI * i / n;
    for (double s : {-0.3, 0.3}) {
      double r = 1 + s * std::cos(a / 2);
      strip.positions.push_back({r * std::cos(a), r * std::sin(a), s * std::sin(a / 2)});
    }
  }
  for (int i = 0; i < n; ++i) {
    std::int64_t a0 = 2 * i, a1 = 2 * i + 1;
    std::int64_t b0 = (2 * i + 2) % (2 * n), b1 = (2 * i + 3) % (2 * n);
    if (i == n - 1) std::swap(b0, b1);  // the half twist
    strip.faces.push_back({a0, b0, b1, a1});
  }
  std::string message = expect_error(clean_mesh(strip), "mesh_not_orientable");
  EXPECT_NE(message.find("edge ("), std::string::npos) << message;
}

TEST(mesh_cleaning, DegenerateAndDuplicateFacesAreDropped) {
  PolygonSoup soup = soup_of(octahedron());
  soup.faces.push_back({4, 2, 0});      // face 0 again, reversed
  soup.faces.push_back({0, 0, 1});      // repeated vertex
  soup.faces.push_back({0, 1});         // not a polygon
  soup.positions.push_back({0, 0, 0});  // the centre, on the segment 0-1
  soup.faces.push_back({0, 6, 1});      // zero area (its edges are not the octahedron's)
  CleanMesh clean = clean_ok(soup);
  ASSERT_EQ(clean.repairs.size(), 2u) << repair_list(clean);
  EXPECT_EQ(clean.repairs[0].kind, "dropped_degenerate_faces");
  EXPECT_EQ(clean.repairs[0].count, 3);
  EXPECT_EQ(clean.repairs[1].kind, "dropped_duplicate_faces");
  EXPECT_EQ(clean.repairs[1].count, 1);
  expect_same_positions(clean.mesh.positions, octahedron().positions);
  EXPECT_EQ(clean.mesh.triangle_count(), 8);
  expect_closed_oriented_manifold(clean);
}

// A point cloud is refused for what it is, not as a mesh whose faces have no area.
TEST(mesh_cleaning, VerticesWithoutFacesAreNoFaces) {
  PolygonSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  auto r = clean_mesh(soup);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, "mesh_no_faces");
  EXPECT_NE(r.error().message.find("3 vertices but no faces"), std::string::npos)
      << r.error().message;
}

TEST(mesh_cleaning, AllDegenerateHasNoArea) {
  SampleMesh line = {{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}},
                     {{0, 1, 2}, {1, 2, 3}, {0, 1, 3}}};
  std::string message = expect_error(clean_mesh(soup_of(line)), "mesh_no_area");
  EXPECT_NE(message.find("3 faces"), std::string::npos) << message;
  SampleMesh points = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}};
  expect_error(clean_mesh(soup_of(points)), "mesh_no_faces");  // points only: no faces at all
  SampleMesh repeated = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {2, 2, 2}}};
  expect_error(clean_mesh(soup_of(repeated)), "mesh_no_area");
}

TEST(mesh_cleaning, SoupIsValidatedWithTheReadersCodes) {
  CleanOptions small;
  small.max_vertices = 5;
  std::string message = expect_error(clean_mesh(soup_of(cube()), small), "mesh_too_many_vertices");
  EXPECT_NE(message.find("cap of 5"), std::string::npos) << message;
  PolygonSoup soup = soup_of(tetrahedron());
  soup.positions[2].z = std::nan("");
  message = expect_error(clean_mesh(soup), "mesh_coordinates_not_finite");
  EXPECT_NE(message.find("vertex 2"), std::string::npos) << message;
  soup = soup_of(tetrahedron());
  soup.faces[1][2] = 7;
  message = expect_error(clean_mesh(soup), "mesh_index_out_of_range");
  EXPECT_NE(message.find("face 1"), std::string::npos) << message;
  EXPECT_NE(message.find("vertex 7"), std::string::npos) << message;
}

// Two far-apart vertices of a sphere glued into one: a vertex with two fans of faces.
TEST(mesh_cleaning, PinchedVertexIsSplit) {
  PolygonSoup soup = testing::soup_of(shapes::icosphere(1));
  const std::int64_t a = 0, b = 3;  // opposite vertices of the icosahedron
  ASSERT_LT(norm(soup.positions[a] + soup.positions[b]), 1e-9);
  for (auto& face : soup.faces)
    for (std::int64_t& v : face)
      if (v == b) v = a;
  CleanMesh clean = clean_ok(soup);
  ASSERT_EQ(clean.repairs.size(), 2u) << repair_list(clean);
  EXPECT_EQ(clean.repairs[0].kind, "dropped_unreferenced_vertices");
  EXPECT_EQ(clean.repairs[1].kind, "split_nonmanifold_vertices");
  EXPECT_EQ(clean.repairs[1].count, 1);
  EXPECT_EQ(clean.mesh.vertex_count(), static_cast<int>(soup.positions.size()));
  EXPECT_EQ(clean.genus, 0);
  expect_closed_oriented_manifold(clean);
}

// Coincident but distinct vertices whose fans merging would only pinch together (as in CGAL's
// cow) stay apart, and the mesh passes unchanged.
TEST(mesh_cleaning, CoincidentVerticesThatOnlyTouchStayApart) {
  PolygonSoup soup = testing::soup_of(shapes::icosphere(1));
  soup.positions[3] = soup.positions[0];
  CleanMesh clean = clean_ok(soup);
  EXPECT_TRUE(clean.repairs.empty()) << repair_list(clean);
  expect_same_positions(clean.mesh.positions, soup.positions);
  for (std::size_t t = 0; t < soup.faces.size(); ++t)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(clean.mesh.triangles[t][k], soup.faces[t][k]);
  expect_closed_oriented_manifold(clean);
}

TEST(mesh_cleaning, UnreferencedVerticesAreDroppedKeepingTheOrder) {
  SampleMesh octa = octahedron();
  PolygonSoup soup;
  for (std::size_t v = 0; v < octa.positions.size(); ++v) {
    soup.positions.push_back(octa.positions[v]);
    soup.positions.push_back({9, 9, 9});  // unused, between every two vertices
  }
  for (auto face : octa.faces) {
    for (std::int64_t& v : face) v *= 2;
    soup.faces.push_back(face);
  }
  CleanMesh clean = clean_ok(soup);
  expect_only_repair(clean, "dropped_unreferenced_vertices", 6);
  expect_same_positions(clean.mesh.positions, octa.positions);
  for (std::size_t t = 0; t < 8; ++t)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(clean.mesh.triangles[t][k], octa.faces[t][k]);
}

TEST(mesh_cleaning, IsDeterministic) {
  PolygonSoup soup = soup_of(joined(cube(), shifted(octahedron(), {4, 0, 0})));
  soup.faces.erase(soup.faces.begin() + 2);
  std::reverse(soup.faces[3].begin(), soup.faces[3].end());
  CleanMesh first = clean_ok(soup);
  CleanMesh second = clean_ok(soup);
  EXPECT_EQ(first.mesh.triangles, second.mesh.triangles);
  expect_same_positions(first.mesh.positions, second.mesh.positions);
  ASSERT_EQ(first.repairs.size(), second.repairs.size());
  for (std::size_t i = 0; i < first.repairs.size(); ++i) {
    EXPECT_EQ(first.repairs[i].kind, second.repairs[i].kind);
    EXPECT_EQ(first.repairs[i].message, second.repairs[i].message);
  }
  expect_closed_oriented_manifold(first);
}

// Timing is for `reebdex bench` (README), not for a test on a shared machine; this checks that a
// 100,000-vertex file goes through.
TEST(mesh_cleaning, HundredThousandVerticesReadAndClean) {
  TriangleMesh torus = shapes::uv_torus(400, 250, 3.0, 1.0);
  SampleMesh sample{torus.positions, {}};
  for (const Triangle& t : torus.triangles) sample.faces.push_back({t[0], t[1], t[2]});
  std::string off = to_off(sample);
  double best = 1e9;
  for (int run = 0; run < 3; ++run) {
    auto start = std::chrono::steady_clock::now();
    Result<PolygonSoup> soup = read_mesh(off, MeshFormat::off);
    ASSERT_TRUE(soup.ok()) << soup.error().message;
    CleanMesh clean = clean_ok(*soup);
    best = std::min(
        best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                  .count());
    EXPECT_EQ(clean.genus, 1);
  }
  std::printf("read + clean of a 100,000-vertex OFF (%zu bytes): %.1f ms\n", off.size(), best);
}

// CGAL's demo meshes (data/meshes of libcgal-demo). A missing file fails the test: the data is
// part of the test setup, not optional.
std::string cgal_mesh(const std::string& name) {
  std::string path = std::string(REEBDEX_CGAL_MESHES_DIR) + "/" + name;
  EXPECT_TRUE(std::filesystem::exists(path))
      << "missing " << path << " (unpack libcgal-demo's data/meshes there)";
  return path;
}

Result<CleanMesh> read_and_clean(const std::string& path, const CleanOptions& options = {}) {
  Result<PolygonSoup> soup = read_mesh_file(path);
  if (!soup) return soup.error();
  return clean_mesh(*soup, options);
}

TEST(cgal_cleaning, ClosedMeshesKeepTheirTopologyAndGenus) {
  const std::pair<const char*, int> meshes[] = {
      {"armadillo.off", 0}, {"camel.off", 0},    {"cow.off", 0}, {"dino.off", 0}, {"hand.off", 0},
      {"man.off", 0},       {"elephant.off", 3}, {"elk.off", 1}, {"eight.off", 2}};
  for (const auto& [name, genus] : meshes) {
    Result<PolygonSoup> soup = read_mesh_file(cgal_mesh(name));
    ASSERT_TRUE(soup.ok()) << name << ": " << soup.error().message;
    Result<CleanMesh> clean = clean_mesh(*soup);
    ASSERT_TRUE(clean.ok()) << name << ": " << clean.error().message;
    EXPECT_TRUE(clean->repairs.empty()) << name << ":\n" << repair_list(*clean);
    EXPECT_EQ(clean->genus, genus) << name;
    EXPECT_EQ(clean->mesh.vertex_count(), static_cast<int>(soup->positions.size())) << name;
    EXPECT_EQ(clean->mesh.triangle_count(), static_cast<int>(soup->faces.size())) << name;
    expect_closed_oriented_manifold(*clean);
  }
}

// lion.off is a statue open at its base (36 edges, a cap of about 21% of its area by the
// perimeter estimate), with four small holes more; pig.off has seven small holes. Both are
// capped into genus-0 surfaces.
TEST(cgal_cleaning, LionAndPigHaveTheirHolesFilled) {
  const std::pair<const char*, int> meshes[] = {{"lion.off", 5}, {"pig.off", 7}};
  for (const auto& [name, holes] : meshes) {
    Result<CleanMesh> clean = read_and_clean(cgal_mesh(name));
    ASSERT_TRUE(clean.ok()) << name << ": " << clean.error().message;
    expect_only_repair(*clean, "filled_holes", holes);
    EXPECT_EQ(clean->genus, 0) << name;
    expect_closed_oriented_manifold(*clean);
  }
}

// pig.stl is another pig: 17 separate open patches that share no vertex (gaps of 0.26 and more
// between their borders). The largest patch keeps a 168-edge opening: it is refused as open.
TEST(cgal_cleaning, PigStlIsOpen) {
  std::string message = expect_error(read_and_clean(cgal_mesh("pig.stl")), "mesh_open");
  EXPECT_NE(message.find("168 edges"), std::string::npos) << message;
}

TEST(cgal_cleaning, CubeOuvertGetsItsHoleFilled) {
  Result<CleanMesh> clean = read_and_clean(cgal_mesh("cube-ouvert.off"));
  ASSERT_TRUE(clean.ok()) << clean.error().message;
  ASSERT_NE(find_repair(*clean, "filled_holes"), nullptr) << repair_list(*clean);
  EXPECT_EQ(find_repair(*clean, "filled_holes")->count, 1);
  EXPECT_NE(find_repair(*clean, "dropped_unreferenced_vertices"), nullptr);  // "1 2 1" is unused
  EXPECT_EQ(clean->genus, 0);
  EXPECT_EQ(clean->mesh.vertex_count(), 9);
  expect_closed_oriented_manifold(*clean);
}

// 106 holes of up to 1.6 in perimeter; its boundary loops touch at 65 coincident vertex pairs,
// which stay apart. Capped, it has the elephant's genus.
TEST(cgal_cleaning, ElephantWithHolesIsCappedToGenusThree) {
  Result<CleanMesh> clean = read_and_clean(cgal_mesh("elephant-with-holes.off"));
  ASSERT_TRUE(clean.ok()) << clean.error().message;
  expect_only_repair(*clean, "filled_holes", 106);
  EXPECT_EQ(clean->genus, 3);
  expect_closed_oriented_manifold(*clean);
}

// Three open components; the largest (1452 of 3417 faces) has a 62-edge opening whose cap would
// be 63% of its area: refused as open. Allowing large caps shows the two dropped components.
TEST(cgal_cleaning, Blobby3ccDropsTwoComponentsAndIsOpen) {
  std::string message = expect_error(read_and_clean(cgal_mesh("blobby_3cc.off")), "mesh_open");
  EXPECT_NE(message.find("62 edges"), std::string::npos) << message;
  CleanOptions lenient;
  lenient.max_hole_area_fraction = 1.0;
  Result<CleanMesh> clean = read_and_clean(cgal_mesh("blobby_3cc.off"), lenient);
  ASSERT_TRUE(clean.ok()) << clean.error().message;
  const Repair* dropped = find_repair(*clean, "dropped_components");
  ASSERT_NE(dropped, nullptr) << repair_list(*clean);
  EXPECT_EQ(dropped->count, 2);
  EXPECT_EQ(clean->mesh.triangle_count(), 1452 + 62);
  EXPECT_EQ(clean->genus, 0);
  expect_closed_oriented_manifold(*clean);
}

// A flat strip: two triangles at each end joined by four zero-area ones. Without them it falls
// apart into two flat pieces, each a disk that is all boundary: refused as open.
TEST(cgal_cleaning, DegenerateSlidingStripIsRefused) {
  std::string message = expect_error(read_and_clean(cgal_mesh("degtri_sliding.off")), "mesh_open");
  EXPECT_NE(message.find("4 edges"), std::string::npos) << message;
}

TEST(tosca_cleaning, AllHundredMeshesReadAndCleanToGenusZero) {
  std::filesystem::path dir = std::filesystem::path(REEBDEX_SHARED_DIR) / "datasets/tosca5k/meshes";
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".off") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 100u);
  double total_ms = 0, worst_ms = 0;
  for (const auto& file : files) {
    auto start = std::chrono::steady_clock::now();
    Result<CleanMesh> clean = read_and_clean(file.string());
    double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    total_ms += ms, worst_ms = std::max(worst_ms, ms);
    ASSERT_TRUE(clean.ok()) << file << ": " << clean.error().message;
    EXPECT_EQ(clean->genus, 0) << file;
    expect_closed_oriented_manifold(*clean);
    if (file.filename() == "victoria10.off") {
      // The one hole of 20 boundary edges is three loops (8 + 6 + 6 edges) a few faces apart.
      expect_only_repair(*clean, "filled_holes", 3);
      EXPECT_NE(clean->repairs[0].message.find("20 boundary edges"), std::string::npos)
          << clean->repairs[0].message;
    } else {
      EXPECT_TRUE(clean->repairs.empty()) << file << ":\n" << repair_list(*clean);
    }
  }
  std::printf(
      "read + clean of a TOSCA mesh (5,000 vertices): %.2f ms on average, %.2f ms at most\n",
      total_ms / files.size(), worst_ms);
  EXPECT_LT(total_ms / files.size(), 40) << "expected a few milliseconds on an idle machine";
}

}  // namespace
}  // namespace reebdex
