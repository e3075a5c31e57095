// The repair modes through the whole analysis: strict refuses what cleaning cannot mend, auto
// wraps exactly that (and meshes that lost a real part) and analyses every other mesh bit for bit
// as strict does, wrap wraps everything.
#include <gtest/gtest.h>

#include <cstring>

#include "core/pipeline/mesh_analysis.h"
#include "support/damaged_meshes.h"
#include "support/mesh_encodings.h"
#include "support/shapes.h"
#include "support/wrap_shapes.h"

namespace reebdex {
namespace {

AnalysisOptions with_mode(RepairMode mode) {
  AnalysisOptions options;
  options.repair = mode;
  return options;
}

MeshAnalysis analyse_ok(const PolygonSoup& soup, RepairMode mode) {
  Result<MeshAnalysis> analysis = analyse_polygon_soup(soup, with_mode(mode));
  EXPECT_TRUE(analysis.ok()) << analysis.error().code << ": " << analysis.error().message;
  return analysis.ok() ? std::move(analysis).value() : MeshAnalysis{};
}

bool has_repair(const MeshAnalysis& a, const std::string& kind) {
  for (const Repair& r : a.clean.repairs)
    if (r.kind == kind) return true;
  return false;
}

void expect_wrapped(const MeshAnalysis& a, int genus) {
  EXPECT_TRUE(has_repair(a, "wrapped"));
  ASSERT_TRUE(a.wrap.has_value());
  EXPECT_LE(a.wrap->wrap_to_input_max, 2.0 / WrapOptions{}.resolution);
  EXPECT_EQ(a.clean.genus, genus);
  EXPECT_EQ(a.signature.genus, genus);
  EXPECT_GE(a.signature.charts.size(), 1u);
}

TEST(SurfaceRepair, StrictRefusesWhatAutoWraps) {
  const PolygonSoup bow_tie = testing::soup_of_pieces(testing::bow_tie_boxes());
  EXPECT_EQ(analyse_polygon_soup(bow_tie, with_mode(RepairMode::strict)).error().code,
            "mesh_not_manifold");
  expect_wrapped(analyse_ok(bow_tie, RepairMode::automatic), 0);

  const PolygonSoup cylinder = testing::soup_of(testing::open_cylinder(1, 1, 12, 48));
  EXPECT_EQ(analyse_polygon_soup(cylinder, with_mode(RepairMode::strict)).error().code,
            "mesh_open");
  expect_wrapped(analyse_ok(cylinder, RepairMode::automatic), 1);
}

TEST(SurfaceRepair, AutoWrapsPiecesThatCleaningWouldDrop) {
  const PolygonSoup dumbbell = testing::soup_of_pieces(testing::dumbbell_pieces());
  const MeshAnalysis strict = analyse_ok(dumbbell, RepairMode::strict);
  EXPECT_TRUE(has_repair(strict, "dropped_components"));  // one sphere kept: half the shape lost
  EXPECT_GT(strict.clean.dropped_area_fraction, 0.4);
  const MeshAnalysis automatic = analyse_ok(dumbbell, RepairMode::automatic);
  expect_wrapped(automatic, 0);
  EXPECT_FALSE(has_repair(automatic, "dropped_components"));
  EXPECT_GT(automatic.signature.surface_area, 1.8 * strict.signature.surface_area);
}

TEST(SurfaceRepair, AutoKeepsASpeckDroppedAndTheMeshExact) {
  // A capsule (area 18.8) and a far triangle of area 0.005: cleaning drops the speck, well under
  // a percent of the area, and auto leaves it at that.
  std::vector<TriangleMesh> pieces{testing::capsule(), TriangleMesh{}};
  pieces[1].positions = {{10, 0, 0}, {10.1, 0, 0}, {10, 0.1, 0}};
  pieces[1].triangles = {{0, 1, 2}};
  const MeshAnalysis a = analyse_ok(testing::soup_of_pieces(pieces), RepairMode::automatic);
  EXPECT_TRUE(has_repair(a, "dropped_components"));
  EXPECT_FALSE(has_repair(a, "wrapped"));
  EXPECT_LT(a.clean.dropped_area_fraction, 0.01);
}

TEST(SurfaceRepair, AutoAnalysesACleanMeshBitForBitAsStrict) {
  for (const TriangleMesh& mesh : {testing::capsule(), testing::with_small_hole()}) {
    const PolygonSoup soup = testing::soup_of(mesh);
    const MeshAnalysis strict = analyse_ok(soup, RepairMode::strict);
    const MeshAnalysis automatic = analyse_ok(soup, RepairMode::automatic);
    EXPECT_FALSE(automatic.wrap.has_value());
    ASSERT_EQ(strict.clean.mesh.vertex_count(), automatic.clean.mesh.vertex_count());
    EXPECT_EQ(std::memcmp(strict.clean.mesh.positions.data(), automatic.clean.mesh.positions.data(),
                          sizeof(Vec3) * strict.clean.mesh.positions.size()),
              0);
    EXPECT_EQ(strict.clean.mesh.triangles, automatic.clean.mesh.triangles);
    ASSERT_EQ(strict.signature.charts.size(), automatic.signature.charts.size());
    for (std::size_t c = 0; c < strict.signature.charts.size(); ++c) {
      const ReebChart &s = strict.signature.charts[c], &t = automatic.signature.charts[c];
      EXPECT_EQ(s.area_ratio, t.area_ratio);
      EXPECT_EQ(s.f_span_ratio, t.f_span_ratio);
      EXPECT_EQ(std::memcmp(s.signature.data(), t.signature.data(), sizeof s.signature), 0);
    }
  }
}

TEST(SurfaceRepair, WrapModeWrapsEvenWhatCleaningMends) {
  // The sphere's single-face holes would be capped by cleaning; the wrap closes them too.
  const PolygonSoup soup = testing::soup_of(testing::sphere_missing_faces());
  EXPECT_FALSE(analyse_ok(soup, RepairMode::automatic).wrap.has_value());
  expect_wrapped(analyse_ok(soup, RepairMode::wrap), 0);
}

}  // namespace
}  // namespace reebdex
