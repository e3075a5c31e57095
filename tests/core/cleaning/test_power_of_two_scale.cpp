// Issue 10 item 1: the analysis does not depend on the coordinates' magnitude. A tetrahedron at
// ±1e40 killed the process: its edge lengths overflowed the fast-marching solver's floats, f was
// infinite everywhere, and the chart partition gave its triangles no pieces, then indexed them.
// Meshes are now analysed scaled by a power of two (exact), and the partition refuses an f it
// cannot cut instead of reading past its arrays.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/cleaning/power_of_two_scale.h"
#include "core/mesh/mesh_connectivity.h"
#include "core/pipeline/mesh_analysis.h"
#include "core/reading/mesh_reader.h"
#include "core/reeb/chart_partition.h"
#include "support/mesh_encodings.h"
#include "support/shapes.h"
#include "support/signature_matching.h"

namespace reebdex {
namespace {

const std::string kCat = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/cat0.off";

MeshAnalysis analysed(const PolygonSoup& soup) {
  auto a = analyse_polygon_soup(soup);
  EXPECT_TRUE(a.ok()) << a.error().code << ": " << a.error().message;
  return a.ok() ? std::move(a).value() : MeshAnalysis{};
}

PolygonSoup scaled(PolygonSoup soup, double x, double y, double z) {
  for (Vec3& p : soup.positions) p = {p.x * x, p.y * y, p.z * z};
  return soup;
}

const PolygonSoup& cat() {
  static const PolygonSoup soup = [] {
    auto read = read_mesh_file(kCat);
    EXPECT_TRUE(read.ok()) << kCat;
    return read.ok() ? std::move(read).value() : PolygonSoup{};
  }();
  return soup;
}

const MeshAnalysis& cat_analysis() {
  static const MeshAnalysis a = analysed(cat());
  return a;
}

// Codes a finite mesh may get: documented, and about the mesh (no internal check failing).
void expect_mesh_error(const Error& error) {
  EXPECT_TRUE(error.code == "mesh_no_area" || error.code == "mesh_open" ||
              error.code == "mesh_not_manifold" || error.code == "mesh_not_orientable" ||
              error.code == "mesh_too_coarse")
      << error.code << ": " << error.message;
}

TEST(power_of_two_scale, NormalisingExponentBringsTheLargestSideIntoHalfToOne) {
  const TriangleMesh mesh = shapes::icosphere(1, 3.0);  // sides of 6
  const int k = normalising_exponent(mesh.positions, mesh.triangles);
  EXPECT_EQ(k, -3);
  const std::vector<Vec3> far = {{1e308, 0, 0}, {-1e308, 1, 0}, {0, 0, 1}};
  const int big = normalising_exponent(far, std::vector<Triangle>{{0, 1, 2}});
  EXPECT_GE(std::ldexp(1e308, big), 0.25);  // half of the side of 2e308
  EXPECT_LT(std::ldexp(1e308, big), 0.5);
  EXPECT_EQ(normalising_exponent(far, std::vector<Triangle>{}), 0);
}

TEST(power_of_two_scale, Issue10Item1_TetrahedronAt1e40IsAnalysedLikeAtOne) {
  const TriangleMesh unit = {{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}},
                             {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}};
  const std::string far =  // the 108-byte file of the report
      "OFF\n4 4 0\n1e40 1e40 1e40\n1e40 -1e40 -1e40\n-1e40 1e40 -1e40\n-1e40 -1e40 1e40\n"
      "3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n";
  ASSERT_EQ(far.size(), 108u);
  auto a = analyse_mesh_bytes(far, MeshFormat::off);
  ASSERT_TRUE(a.ok()) << a.error().code << ": " << a.error().message;
  const MeshAnalysis b = analysed(testing::soup_of(unit));
  EXPECT_EQ(a->signature.feature_points.vertices, b.signature.feature_points.vertices);
  const auto pairing = testing::pair_charts(a->signature.charts, b.signature.charts);
  EXPECT_TRUE(pairing.same_counts);
  EXPECT_LE(pairing.worst, 1e-3);
  // In the file's units: four equilateral faces of side 2√2 × 1e40.
  EXPECT_NEAR(a->signature.surface_area / 1e80, 8 * std::sqrt(3.0), 1e-9);
}

TEST(power_of_two_scale, Issue10Item1_PartitionRefusesAnFItCannotCut) {
  // Before the fix an f equal on a whole triangle gave it zero pieces, read past the arrays.
  const TriangleMesh mesh = shapes::icosphere(2);
  auto connectivity = MeshConnectivity::build(mesh);
  ASSERT_TRUE(connectivity.ok());
  const std::vector<double> flat(mesh.positions.size(), 1.0), infinite(flat.size(), INFINITY);
  const std::vector<int> nodes = {0, 1};
  for (const auto* f : {&flat, &infinite}) {
    auto cut = partition_into_charts(mesh, *connectivity, *f, nodes);
    ASSERT_FALSE(cut.ok());
    EXPECT_EQ(cut.error().code, "reeb_graph_inconsistent");
  }
}

TEST(power_of_two_scale, Issue10Item1_PowersOfTwoGiveTheSameAnalysisBitForBit) {
  const MeshAnalysis& base = cat_analysis();
  for (int k : {-1000, -130, 133, 500, 1000}) {
    const double s = std::ldexp(1.0, k);
    const MeshAnalysis a = analysed(scaled(cat(), s, s, s));
    ASSERT_EQ(a.signature.charts.size(), base.signature.charts.size()) << "2^" << k;
    for (std::size_t c = 0; c < a.signature.charts.size(); ++c) {
      EXPECT_EQ(a.signature.charts[c].signature, base.signature.charts[c].signature) << k;
      EXPECT_EQ(a.signature.charts[c].area_ratio, base.signature.charts[c].area_ratio) << k;
    }
    EXPECT_EQ(a.signature.feature_points.vertices, base.signature.feature_points.vertices);
    EXPECT_EQ(a.signature.surface_area, saturating_ldexp(base.signature.surface_area, 2 * k));
    EXPECT_EQ(a.signature.feature_points.diameter,
              std::ldexp(base.signature.feature_points.diameter, k));
    EXPECT_EQ(a.clean.mesh.positions[7].x, std::ldexp(base.clean.mesh.positions[7].x, k));
  }
}

TEST(power_of_two_scale, Issue10Item1_PowersOfTenGiveTheSameCharts) {
  const MeshAnalysis& base = cat_analysis();
  for (double s : {1e-300, 1e-40, 1e40, 1e150, 1e300}) {
    const MeshAnalysis a = analysed(scaled(cat(), s, s, s));
    const auto pairing = testing::pair_charts(a.signature.charts, base.signature.charts);
    EXPECT_TRUE(pairing.same_counts) << s;
    EXPECT_LE(pairing.worst, 1e-3) << s;
    EXPECT_NEAR(a.signature.feature_points.diameter / s / base.signature.feature_points.diameter, 1,
                1e-6)
        << s;
    // 1e-600 and 1e600 are no doubles: the area saturates at the ends of the range.
    EXPECT_GT(a.signature.surface_area, 0) << s;
    EXPECT_TRUE(std::isfinite(a.signature.surface_area)) << s;
  }
}

TEST(power_of_two_scale, Issue10Item1_MixedMagnitudesNeverCrash) {
  // One axis at 1e200 and another at 1e-200: a sheet, refused or analysed, never an internal error.
  for (auto [x, y, z] : {std::array{1e200, 1e-200, 1.0}, std::array{1e-300, 1.0, 1e300},
                         std::array{1e30, 1e-30, 1e10}}) {
    auto a = analyse_polygon_soup(scaled(cat(), x, y, z));
    if (!a.ok()) expect_mesh_error(a.error());
  }
  // A sphere of 1e-300 with one vertex at 1e300: the vertex goes, the sphere is analysed.
  TriangleMesh sphere = shapes::icosphere(3, 1e-300);
  sphere.positions[5] = {1e300, 1e300, -1e300};
  auto a = analyse_polygon_soup(testing::soup_of(sphere));
  ASSERT_TRUE(a.ok()) << a.error().code << ": " << a.error().message;
  EXPECT_NEAR(a->signature.feature_points.diameter / 1e-300, std::numbers::pi, 0.1);
  EXPECT_EQ(a->signature.surface_area, std::numeric_limits<double>::denorm_min());
}

TEST(power_of_two_scale, Issue10Item1_FarFromTheOriginIsAnalysedOrHasNoArea) {
  // Centred at 1e300: with a radius of 1 every vertex is the same double (no area); with a
  // radius of 2^-40 of the centre a dozen bits are left per coordinate.
  for (double radius : {1.0, std::ldexp(1e300, -40), std::ldexp(1e300, -20)}) {
    TriangleMesh sphere = shapes::icosphere(3, radius);
    for (Vec3& p : sphere.positions) p = p + Vec3{1e300, -1e300, 1e300};
    auto a = analyse_polygon_soup(testing::soup_of(sphere));
    if (radius == 1.0) {
      ASSERT_FALSE(a.ok());
      EXPECT_EQ(a.error().code, "mesh_no_area");
    } else if (!a.ok()) {
      expect_mesh_error(a.error());
    }
  }
}

}  // namespace
}  // namespace reebdex
