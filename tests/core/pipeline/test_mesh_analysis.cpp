// From bytes to charts through the shared entry point: format sniffing, coarse meshes refined
// before analysis, and errors passed through with their codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <string>

#include "core/evaluation/part_cutting.h"
#include "core/geodesics/fast_marching.h"
#include "core/mesh/mesh_writing.h"
#include "core/pipeline/mesh_analysis.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

// The corner of a cube cut off: three right angles at the origin, so each of the four corners is
// an extremity (on a regular tetrahedron the farthest points are face centres instead).
TriangleMesh tetrahedron() {
  return {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
          {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
}

TEST(MeshAnalysis, TetrahedronIsRefinedAndGetsAFeaturePointPerCorner) {
  auto a = analyse_mesh_bytes(off_text(tetrahedron()), MeshFormat::off);
  ASSERT_TRUE(a.ok()) << a.error().code << ": " << a.error().message;
  ASSERT_FALSE(a->clean.repairs.empty());
  EXPECT_EQ(a->clean.repairs.back().kind, "subdivided_coarse_mesh");
  EXPECT_GE(a->clean.mesh.vertex_count(), 500);
  EXPECT_EQ(a->signature.feature_points.vertices.size(), 4u);
  for (const ReebChart& c : a->signature.charts)
    EXPECT_EQ(c.euler_characteristic, c.type == ChartType::disk ? 1 : 0);
}

TEST(MeshAnalysis, WithoutRefinementATetrahedronIsTooCoarse) {
  AnalysisOptions options;
  options.min_vertices = 0;
  auto a = analyse_mesh_bytes(off_text(tetrahedron()), MeshFormat::off, options);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().code, "mesh_too_coarse");
}

TEST(MeshAnalysis, FineMeshesAreNotRefined) {
  auto a = analyse_mesh_bytes(off_text(shapes::icosphere(3)), MeshFormat::off);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->clean.mesh.vertex_count(), 642);
  EXPECT_TRUE(a->clean.repairs.empty());
}

// The spectrum computed beside the signature, on its own thread, is the one computed after it,
// bit for bit, and the analysis's total is then its wall time (not the sum of the two).
TEST(MeshAnalysis, SpectrumBesideTheSignatureIsTheSameAsAfterIt) {
  const std::string bytes = off_text(shapes::body_with_limbs(4, 8));
  AnalysisOptions after;
  after.spectrum_beside_signature = false;
  auto one = analyse_mesh_bytes(bytes, MeshFormat::off, after);
  auto two = analyse_mesh_bytes(bytes, MeshFormat::off);
  ASSERT_TRUE(one.ok() && two.ok());
  EXPECT_FALSE(one->spectrum_in_parallel);
  EXPECT_TRUE(two->spectrum_in_parallel);
  ASSERT_EQ(two->spectrum.size(), 20u);
  EXPECT_EQ(one->spectrum, two->spectrum);
  // Side by side, the total is less than the sum of the parts and at least the longer of the two
  // sides: the signature, and the spectrum then the rigid term on the other thread. (The sum
  // once left the rigid term out, which failed whenever a loaded machine made it the longer.)
  const double before = two->read_ms + two->simplify_ms + two->clean_ms;
  const double signature_ms = two->signature.timings_ms.total();
  const double beside_ms = two->spectrum_ms + two->rigid_ms;
  ASSERT_GT(signature_ms, 0);
  ASSERT_GT(two->spectrum_ms, 0);
  EXPECT_LT(two->total_ms(), before + signature_ms + beside_ms);
  EXPECT_GE(two->total_ms(), before + std::max(signature_ms, beside_ms));
}

// A collection made before the spectrum asks for none: none is computed.
TEST(MeshAnalysis, NoEigenvaluesNoSpectrum) {
  AnalysisOptions options;
  options.spectrum.eigenvalues = 0;
  auto a = analyse_mesh_bytes(off_text(shapes::icosphere(3)), MeshFormat::off, options);
  ASSERT_TRUE(a.ok());
  EXPECT_TRUE(a->spectrum.empty());
}

// A client gone while the signature and the spectrum are computed side by side (the hook then
// called from both threads) stops the analysis with the deadline's error, the thread joined.
TEST(MeshAnalysis, CancelledWhileBothThreadsRunReturnsTheDeadlinesError) {
  const std::string bytes = off_text(shapes::body_with_limbs(4, 8));
  std::atomic<int> checks = 0;  // how often a whole analysis checks
  AnalysisOptions counted;
  counted.deadline = AnalysisDeadline::after(0, [&] { return ++checks < 0; });
  ASSERT_TRUE(analyse_mesh_bytes(bytes, MeshFormat::off, counted).ok());
  ASSERT_GT(checks.load(), 8);
  for (int allowed : {checks / 4, checks / 2, checks * 3 / 4, checks - 2}) {
    std::atomic<int> calls = 0;
    AnalysisOptions options;
    options.deadline = AnalysisDeadline::after(0, [&] { return ++calls > allowed; });
    auto a = analyse_mesh_bytes(bytes, MeshFormat::off, options);
    ASSERT_FALSE(a.ok()) << allowed;
    EXPECT_EQ(a.error().code, "analysis_cancelled") << allowed;
  }
}

TEST(MeshAnalysis, UnknownFormatIsSniffedFromTheContent) {
  auto a = analyse_mesh_bytes(off_text(shapes::icosphere(3)), MeshFormat::unknown);
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a->clean.mesh.vertex_count(), 642);
}

TEST(MeshAnalysis, ReaderErrorsKeepTheirCode) {
  auto a = analyse_mesh_bytes("OFF\n3 1 0\n0 0 0\n1 0 0\n", MeshFormat::off);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().code, "mesh_truncated");
}

}  // namespace
}  // namespace reebdex

namespace reebdex {
namespace {

// Parts of shapes as a partial search analyses them (part_analysis_options): TOSCA meshes cut
// open at 40 % of their geodesic diameter around their first feature point, as reebdex cut-parts
// does. The cut is capped however large (refused as mesh_open without a cap). A feature point
// within 1.5 cap radii of the cap's centre is the cut's end, not a tip: dropped, unless fewer
// than two would be left (then that end's disk is marked over the cut); without the holes read as
// cuts, the end is a feature point. Charts over the cap are marked, the tips' disks are not.
TEST(MeshAnalysis, APartIsCappedAndItsCutIsNotTakenForATip) {
  int dropped = 0;
  for (const char* name : {"cat0", "david0", "horse0", "centaur0"}) {
    SCOPED_TRACE(name);
    auto whole = analyse_mesh_file(std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/" +
                                   name + ".off");
    ASSERT_TRUE(whole) << whole.error().message;
    const TriangleMesh& mesh = whole->clean.mesh;
    const int tip = whole->signature.feature_points.vertices[0];
    const int centres[] = {tip};
    const TriangleMesh part = cut_part(mesh, geodesic_distances(mesh, centres), tip,
                                       0.4 * whole->signature.feature_points.diameter);
    const std::string bytes = off_text(part);

    AnalysisOptions strict;
    strict.repair = RepairMode::strict;
    strict.clean.max_hole_area_fraction = 0;  // no cap: the cut as it is
    auto open = analyse_mesh_bytes(bytes, MeshFormat::off, strict);
    ASSERT_FALSE(open);
    EXPECT_EQ(open.error().code, "mesh_open");
    const AnalysisOptions as_part = part_analysis_options(strict);
    auto a = analyse_mesh_bytes(bytes, MeshFormat::off, as_part);
    ASSERT_TRUE(a) << a.error().message;
    ASSERT_GE(a->clean.caps.size(), 1u);
    std::vector<char> at_cut(a->clean.mesh.positions.size(), 0);
    for (const HoleCap& cap : a->clean.caps) {
      const int from[] = {cap.centre};
      const std::vector<double> d = geodesic_distances(a->clean.mesh, from);
      for (std::size_t v = 0; v < d.size(); ++v) at_cut[v] |= d[v] <= 1.5 * cap.radius;
    }
    const auto ends_at_cut = [&](const MeshAnalysis& m) {
      int n = 0;
      for (int v : m.signature.feature_points.vertices) n += at_cut[std::size_t(v)];
      return n;
    };
    AnalysisOptions capped_only = as_part;
    capped_only.holes_are_cuts = false;
    auto b = analyse_mesh_bytes(bytes, MeshFormat::off, capped_only);
    ASSERT_TRUE(b) << b.error().message;
    EXPECT_GE(ends_at_cut(*b), 1);  // unread, the cut's end is a feature point
    for (const ReebChart& c : b->signature.charts) EXPECT_FALSE(c.over_cut);
    const std::size_t points = a->signature.feature_points.vertices.size();
    if (ends_at_cut(*a) > 0) {
      EXPECT_EQ(b->signature.feature_points.vertices.size() - std::size_t(ends_at_cut(*b)), 1u)
          << "an end at the cut is kept only when one feature point would be left";
      EXPECT_EQ(points, b->signature.feature_points.vertices.size());
    } else {
      ++dropped;
    }
    int over_cut = 0;
    for (const ReebChart& c : a->signature.charts) {
      over_cut += c.over_cut;
      const ReebNode& lower = a->signature.reeb_graph.nodes[std::size_t(c.lower_node)];
      if (c.type == ChartType::disk && lower.kind == CriticalKind::minimum) {
        EXPECT_EQ(c.over_cut, bool(at_cut[std::size_t(lower.vertex)])) << "chart " << c.id;
      }
    }
    EXPECT_GE(over_cut, 1);
    EXPECT_LT(over_cut, int(a->signature.charts.size()));
  }
  EXPECT_GE(dropped, 1);  // at least one part had enough tips for its cut's end to be dropped
}

// Only the widest 16 holes of a part are read as cuts (each costs a geodesic run: 33,000 small
// holes once took 10.6 s to analyse against 0.46 s globally), widest first, ties in order; a
// sphere with 25 holes punched is still analysed as a part, every hole capped.
TEST(MeshAnalysis, APartReadsOnlyItsWidestHolesAsCuts) {
  std::vector<HoleCap> caps;
  for (int i = 0; i < 40; ++i) caps.push_back({i, double((i * 7) % 20)});  // radii 0..19, twice
  const std::vector<HoleCap> cuts = widest_cuts(caps);
  ASSERT_EQ(cuts.size(), kMaxCuts);
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    EXPECT_GE(cuts[i].radius, 12.0);  // the 16 widest of radii 19, 19, 18, 18, ..., 12, 12
    if (i == 0) continue;
    EXPECT_GE(cuts[i - 1].radius, cuts[i].radius);
    if (cuts[i - 1].radius == cuts[i].radius) {
      EXPECT_LT(cuts[i - 1].centre, cuts[i].centre);
    }
  }
  EXPECT_EQ(widest_cuts({{3, 1.0}}).size(), 1u);

  TriangleMesh sphere = shapes::icosphere(3);
  std::vector<Triangle> kept;
  for (std::size_t t = 0; t < sphere.triangles.size(); ++t)
    if (t % 32 != 5) kept.push_back(sphere.triangles[t]);  // 40 triangles out: 25 holes
  sphere.triangles = kept;
  auto a = analyse_mesh_bytes(off_text(sphere), MeshFormat::off, part_analysis_options({}));
  ASSERT_TRUE(a) << a.error().message;
  EXPECT_GT(a->clean.caps.size(), kMaxCuts);  // every hole capped, more than are read as cuts
}

}  // namespace
}  // namespace reebdex
