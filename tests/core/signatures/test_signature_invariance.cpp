// Rigid motions, uniform scaling (by 0.01 and by 100) and renumbering of vertices and faces leave
// the multiset of (chart type, signature) unchanged: within 1e-3 per chart (L1 / 64).
#include <gtest/gtest.h>

#include "core/cleaning/mesh_cleaning.h"
#include "core/reading/mesh_reader.h"
#include "core/signatures/shape_signature.h"
#include "support/shapes.h"
#include "support/signature_matching.h"

namespace reebdex {
namespace {

constexpr double kTolerance = 1e-3;

ShapeSignature signature_of(const TriangleMesh& mesh, int genus) {
  auto s = compute_shape_signature(mesh, genus);
  EXPECT_TRUE(s.ok()) << s.error().message;
  return s.ok() ? *s : ShapeSignature{};
}

void expect_same_charts(const ShapeSignature& a, const ShapeSignature& b) {
  const auto pairing = testing::pair_charts(a.charts, b.charts);
  EXPECT_TRUE(pairing.same_counts) << a.charts.size() << " vs " << b.charts.size() << " charts";
  EXPECT_LE(pairing.worst, kTolerance);
}

struct Shape {
  const char* name;
  TriangleMesh mesh;
  int genus;
};

class Invariance : public ::testing::TestWithParam<int> {
 public:
  static Shape shape(int which) {
    if (which == 0) return {"body with 4 limbs", shapes::body_with_limbs(4, 12), 0};
    if (which == 1) return {"genus 2", shapes::genus_surface(2, 10), 2};
    return {"TOSCA cat", real_mesh("cat3.off"), 0};
  }
  static TriangleMesh real_mesh(const std::string& name) {
    // Appended, not concatenated: GCC 12 at -O1 warns on `std::string(literal) + literal` here
    // (-Warray-bounds, a false positive in the inlined move).
    std::string path = REEBDEX_SHARED_DIR;
    path.append("/datasets/tosca5k/meshes/").append(name);
    auto soup = read_mesh_file(path);
    EXPECT_TRUE(soup.ok()) << name;
    if (!soup) return {};
    auto clean = clean_mesh(*soup);
    EXPECT_TRUE(clean.ok()) << name;
    return clean ? clean->mesh : TriangleMesh{};
  }
};

TEST_P(Invariance, RigidMotion) {
  const Shape s = shape(GetParam());
  const auto moved =
      shapes::transformed(s.mesh, shapes::rotation_matrix({1, 2, 3}, 0.7), {5, -3, 2}, 1);
  expect_same_charts(signature_of(s.mesh, s.genus), signature_of(moved, s.genus));
}

TEST_P(Invariance, ScaleByOneHundredth) {
  const Shape s = shape(GetParam());
  const auto small =
      shapes::transformed(s.mesh, shapes::rotation_matrix({0, 0, 1}, 0), {0, 0, 0}, 0.01);
  expect_same_charts(signature_of(s.mesh, s.genus), signature_of(small, s.genus));
}

TEST_P(Invariance, ScaleByOneHundred) {
  const Shape s = shape(GetParam());
  const auto large =
      shapes::transformed(s.mesh, shapes::rotation_matrix({0, 0, 1}, 0), {0, 0, 0}, 100);
  expect_same_charts(signature_of(s.mesh, s.genus), signature_of(large, s.genus));
}

TEST_P(Invariance, RenumberedVerticesAndFaces) {
  const Shape s = shape(GetParam());
  expect_same_charts(signature_of(s.mesh, s.genus),
                     signature_of(shapes::renumbered(s.mesh, 1234), s.genus));
}

// Repaired meshes have high-valence cap centres and multi-saddles, where cancelled branches must
// be glued back by geometry, not by triangle order: every renumbering gives the same charts.
TEST(InvarianceCheck, RenumberedRepairedMeshGivesTheSameCharts) {
  std::string path = REEBDEX_CGAL_MESHES_DIR;
  path.append("/elephant-with-holes.off");
  auto soup = read_mesh_file(path);
  ASSERT_TRUE(soup.ok());
  auto clean = clean_mesh(*soup);
  ASSERT_TRUE(clean.ok());
  const auto original = signature_of(clean->mesh, 3);
  for (unsigned seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_same_charts(original, signature_of(shapes::renumbered(clean->mesh, seed), 3));
  }
}

// The comparison is not vacuous: another pose of the same cat is not within the tolerance.
TEST(InvarianceCheck, AnotherPoseIsNotWithinTolerance) {
  const auto a = signature_of(Invariance::real_mesh("cat3.off"), 0);
  const auto b = signature_of(Invariance::real_mesh("cat4.off"), 0);
  const auto pairing = testing::pair_charts(a.charts, b.charts);
  EXPECT_TRUE(!pairing.same_counts || pairing.worst > 10 * kTolerance);
}

// A generated genus-0 body, a generated genus-2 surface and a real mesh.
INSTANTIATE_TEST_SUITE_P(LimbsGenusTwoAndCat, Invariance, ::testing::Values(0, 1, 2));

}  // namespace
}  // namespace reebdex
