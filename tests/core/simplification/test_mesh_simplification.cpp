// Simplification of meshes over the analysis budget: simplify_mesh reaches about its target and
// leaves a mesh that cleans to a closed manifold of the same genus; the pipeline reports it as the
// repair "simplified" and leaves meshes at or under the budget exactly as before; the decimated
// armadillo's charts stay close to the full one's (closer than to another model's).
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "core/cleaning/mesh_cleaning.h"
#include "core/matching/chart_set.h"
#include "core/matching/model_distance.h"
#include "core/pipeline/collection_settings.h"
#include "core/pipeline/mesh_analysis.h"
#include "core/reading/mesh_reader.h"
#include "core/simplification/mesh_simplification.h"
#include "support/primitive_shapes.h"

namespace reebdex {
namespace {

const std::string kArmadillo = std::string(REEBDEX_CGAL_MESHES_DIR) + "/armadillo.off";
const std::string kCentaur =
    std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/centaur0.off";

PolygonSoup soup_of(const TriangleMesh& mesh) {
  PolygonSoup soup;
  soup.positions = mesh.positions;
  for (const Triangle& t : mesh.triangles) soup.faces.push_back({t[0], t[1], t[2]});
  return soup;
}

TriangleMesh armadillo() {
  auto soup = read_mesh_file(kArmadillo);
  EXPECT_TRUE(soup) << kArmadillo;
  if (!soup) return {};
  auto clean = clean_mesh(*soup);
  EXPECT_TRUE(clean);
  return clean ? clean->mesh : TriangleMesh{};
}

// Cleans the simplified mesh and checks it is closed (clean_mesh guarantees it or fails) with
// the given genus, and that cleaning only capped fold holes (no component, no vertex lost).
void expect_closed_with_genus(const SimplifiedMesh& simplified, int genus,
                              const std::string& name) {
  auto clean = clean_mesh(soup_of(simplified.mesh));
  ASSERT_TRUE(clean) << name << ": " << clean.error().message;
  EXPECT_EQ(clean->genus, genus) << name;
  for (const Repair& r : clean->repairs)
    EXPECT_TRUE(r.kind == "filled_holes" || r.kind == "dropped_unreferenced_vertices")
        << name << ": " << r.kind << " " << r.message;
}

TEST(MeshSimplification, ReachesAboutTheTargetAndStaysClosedWithItsGenus) {
  const TriangleMesh full = armadillo();
  ASSERT_EQ(full.vertex_count(), 26002);
  for (int target : {20000, 10000, 3000}) {
    SimplifiedMesh s = simplify_mesh(full, target);
    EXPECT_GE(s.mesh.vertex_count(), target * 0.97) << target;
    EXPECT_LE(s.mesh.vertex_count(), target * 1.03) << target;
    expect_closed_with_genus(s, 0, "armadillo to " + std::to_string(target));
  }
  const TriangleMesh torus = shapes::uv_torus(200, 60, 1.0, 0.3);  // 12,000 vertices, genus 1
  SimplifiedMesh s = simplify_mesh(torus, 2000);
  EXPECT_NEAR(s.mesh.vertex_count(), 2000, 60);
  expect_closed_with_genus(s, 1, "torus");
}

// A large mesh is simplified in parts with their borders kept, then as a whole: still closed with
// its genus, at the target like the whole mesh's simplification, its largest error of the same
// order, and the same whatever the thread count.
TEST(MeshSimplification, PartsMeetAlongTheirBordersWhateverTheThreadCount) {
  const TriangleMesh full = armadillo();  // 51,998 faces: 13 parts of 4,096 or fewer
  SimplifiedMesh whole = simplify_mesh(full, 8000);
  SimplifiedMesh one =
      simplify_mesh(full, 8000, {.parts_above_faces = 10000, .part_faces = 4096, .threads = 1});
  for (int threads : {2, 3}) {
    SimplifiedMesh more = simplify_mesh(
        full, 8000, {.parts_above_faces = 10000, .part_faces = 4096, .threads = threads});
    EXPECT_EQ(one.mesh.triangles, more.mesh.triangles) << threads;
    ASSERT_EQ(one.mesh.positions.size(), more.mesh.positions.size()) << threads;
    EXPECT_EQ(std::memcmp(one.mesh.positions.data(), more.mesh.positions.data(),
                          one.mesh.positions.size() * sizeof(Vec3)),
              0)
        << threads;
  }
  EXPECT_NE(one.mesh.triangles, whole.mesh.triangles);  // the parts did change the collapses
  EXPECT_GE(one.mesh.vertex_count(), 8000 * 0.97);
  EXPECT_LE(one.mesh.vertex_count(), 8000 * 1.03);
  EXPECT_LT(one.relative_error, 3 * whole.relative_error)
      << one.relative_error << " against " << whole.relative_error;
  expect_closed_with_genus(one, 0, "armadillo in parts");
}

// The deadline is checked between parts, on the calling thread only (the daemon's hook asks that
// thread's connection), and once it has passed no part is started.
TEST(MeshSimplification, PartsStopAtTheDeadlineCheckedOnTheCallingThread) {
  const TriangleMesh full = armadillo();
  std::vector<std::thread::id> askers;
  const AnalysisDeadline cancelled(AnalysisDeadline::Clock::time_point::max(), [&] {
    askers.push_back(std::this_thread::get_id());
    return true;
  });
  const SimplifiedMesh s = simplify_mesh(
      full, 8000,
      {.parts_above_faces = 10000, .part_faces = 4096, .threads = 2, .deadline = &cancelled});
  ASSERT_FALSE(askers.empty());
  for (std::thread::id asker : askers) EXPECT_EQ(asker, std::this_thread::get_id());
  EXPECT_LE(askers.size(), 2u);  // the first part on this thread stopped the rest
  EXPECT_TRUE(s.mesh.triangles.empty());
  // Through the pipeline (its first check passes, the one after the simplification does not): the
  // analysis is cancelled there, its meaningless mesh never cleaned.
  int calls = 0;
  AnalysisOptions options;
  options.simplify_above = 8000;
  options.deadline =
      AnalysisDeadline(AnalysisDeadline::Clock::time_point::max(), [&] { return ++calls > 1; });
  auto a = analyse_polygon_soup(soup_of(full), options);
  ASSERT_FALSE(a);
  EXPECT_EQ(a.error().code, "analysis_cancelled");
}

TEST(MeshSimplification, KeepsInputVerticesInOrderAndLeavesSmallMeshesAlone) {
  const TriangleMesh sphere = shapes::icosphere(4);  // 2,562 vertices
  SimplifiedMesh same = simplify_mesh(sphere, sphere.vertex_count());
  EXPECT_EQ(same.mesh.positions.size(), sphere.positions.size());
  EXPECT_EQ(same.mesh.triangles, sphere.triangles);
  SimplifiedMesh s = simplify_mesh(sphere, 500);
  // Every kept vertex is an input vertex, in input order, with its exact double position.
  std::size_t next = 0;
  for (const Vec3& p : s.mesh.positions) {
    while (next < sphere.positions.size() &&
           std::memcmp(&sphere.positions[next], &p, sizeof p) != 0)
      ++next;
    ASSERT_LT(next, sphere.positions.size());
    ++next;
  }
}

// A sphere has 2V - 4 faces: a target of one vertex fewer once asked meshoptimizer for more
// indices than the mesh has, and its assertion aborted the process (a 5,001-vertex TOSCA mesh
// simplified for its spectrum; a 100,001-vertex upload for the analysis).
TEST(MeshSimplification, TargetJustBelowTheVertexCountIsReachedWithoutAborting) {
  const TriangleMesh sphere = shapes::icosphere(4);  // 2,562 vertices, 5,120 faces
  const SimplifiedMesh s = simplify_mesh(sphere, sphere.vertex_count() - 1);
  EXPECT_LE(s.mesh.vertex_count(), sphere.vertex_count());
  EXPECT_GT(s.mesh.vertex_count(), sphere.vertex_count() - 10);
  const SimplifiedMesh halved =
      simplify_mesh(sphere, sphere.vertex_count() - 1, {.parts_above_faces = 1000});
  EXPECT_LE(halved.mesh.vertex_count(), sphere.vertex_count());
}

TEST(MeshSimplification, PipelineReportsItAsARepair) {
  AnalysisOptions options;
  options.simplify_above = 10000;
  auto a = analyse_mesh_file(kArmadillo, options);
  ASSERT_TRUE(a) << a.error().message;
  ASSERT_FALSE(a->clean.repairs.empty());
  const Repair& r = a->clean.repairs.front();
  EXPECT_EQ(r.kind, "simplified");
  const int kept = 26002 - r.count;
  EXPECT_NEAR(kept, 10000, 300);
  EXPECT_EQ(r.message.rfind("from 26002 to " + std::to_string(kept) + " vertices (", 0), 0u)
      << r.message;
  // Cleaning may cap fold holes, adding a few vertices; nothing else.
  EXPECT_GE(a->clean.mesh.vertex_count(), kept);
  EXPECT_LE(a->clean.mesh.vertex_count(), kept + 50);
  EXPECT_EQ(a->clean.genus, 0);
  EXPECT_EQ(a->signature.reeb_graph.loops(), 0);
}

// An STL-like soup (three vertices of its own per triangle) is welded before it is simplified:
// unwelded, no edge could collapse.
TEST(MeshSimplification, UnweldedSoupIsWeldedFirst) {
  const TriangleMesh sphere = shapes::icosphere(5);  // 10,242 vertices, 20,480 triangles
  PolygonSoup soup;
  for (const Triangle& t : sphere.triangles) {
    const auto base = static_cast<std::int64_t>(soup.positions.size());
    for (int v : t) soup.positions.push_back(sphere.positions[v]);
    soup.faces.push_back({base, base + 1, base + 2});
  }
  AnalysisOptions options;
  options.simplify_above = 3000;
  auto a = analyse_polygon_soup(soup, options);
  ASSERT_TRUE(a) << a.error().message;
  const Repair& r = a->clean.repairs.front();
  EXPECT_EQ(r.kind, "simplified");
  EXPECT_NE(r.message.find("the file's 61440 vertices had 10242 distinct positions"),
            std::string::npos)
      << r.message;
  EXPECT_NEAR(a->clean.mesh.vertex_count(), 3000, 100);
}

// At or under the budget the simplifier never runs: the analysis is bit for bit the one with
// simplification off.
TEST(MeshSimplification, MeshAtTheBudgetIsAnalysedExactlyAsBefore) {
  AnalysisOptions at_budget, off;
  at_budget.simplify_above = 26002;
  off.simplify_above = 1'000'000'000;
  auto a = analyse_mesh_file(kArmadillo, at_budget);
  auto b = analyse_mesh_file(kArmadillo, off);
  ASSERT_TRUE(a && b);
  EXPECT_TRUE(a->clean.repairs.empty());
  ASSERT_EQ(a->clean.mesh.positions.size(), b->clean.mesh.positions.size());
  EXPECT_EQ(std::memcmp(a->clean.mesh.positions.data(), b->clean.mesh.positions.data(),
                        a->clean.mesh.positions.size() * sizeof(Vec3)),
            0);
  EXPECT_EQ(a->clean.mesh.triangles, b->clean.mesh.triangles);
  ASSERT_EQ(a->signature.charts.size(), b->signature.charts.size());
  for (std::size_t c = 0; c < a->signature.charts.size(); ++c)
    EXPECT_EQ(a->signature.charts[c].signature, b->signature.charts[c].signature) << c;
}

TEST(MeshSimplification, DecimatedArmadilloChartsStayCloseToTheFullOnes) {
  AnalysisOptions full_options, decimated_options;
  decimated_options.simplify_above = 10000;
  auto full = analyse_mesh_file(kArmadillo, full_options);
  auto decimated = analyse_mesh_file(kArmadillo, decimated_options);
  auto centaur = analyse_mesh_file(kCentaur, full_options);
  ASSERT_TRUE(full && decimated && centaur);
  EXPECT_NEAR(decimated->signature.feature_points.vertices.size(),
              full->signature.feature_points.vertices.size(), 1);
  EXPECT_NEAR(decimated->signature.charts.size(), full->signature.charts.size(), 1);
  const ModelDistanceOptions distance = CollectionSettings{}.distance;
  const ChartSet full_charts = chart_set(full->signature);
  const double to_decimated =
      model_distance(full_charts, chart_set(decimated->signature), distance).distance;
  const double to_centaur =
      model_distance(full_charts, chart_set(centaur->signature), distance).distance;
  EXPECT_LT(to_decimated, 0.25 * to_centaur)
      << "decimated " << to_decimated << ", centaur " << to_centaur;
}

}  // namespace
}  // namespace reebdex
