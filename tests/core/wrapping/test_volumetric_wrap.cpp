// The volumetric wrap on soups with known answers: one closed surface of the expected genus and
// extent for overlapping, touching and non-manifold pieces, open surfaces closed, cavities and far
// pieces handled as documented, the deviation within its bound, the same wrap every time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/cleaning/mesh_cleaning.h"
#include "core/wrapping/volumetric_wrap.h"
#include "support/mesh_encodings.h"
#include "support/shapes.h"
#include "support/wrap_shapes.h"

namespace reebdex {
namespace {

using testing::soup_of_pieces;

WrappedMesh wrap_ok(const PolygonSoup& soup, const WrapOptions& options = {}) {
  Result<WrappedMesh> wrapped = wrap_soup(soup, options);
  EXPECT_TRUE(wrapped.ok()) << wrapped.error().code << ": " << wrapped.error().message;
  return wrapped.ok() ? std::move(wrapped).value() : WrappedMesh{};
}

// The wrap through clean_mesh, as the pipeline does: it must be accepted as it is.
CleanMesh clean_wrap(const WrappedMesh& wrap) {
  Result<CleanMesh> clean = clean_mesh(testing::soup_of(wrap.mesh));
  EXPECT_TRUE(clean.ok()) << clean.error().code << ": " << clean.error().message;
  if (!clean.ok()) return {};
  for (const Repair& r : clean->repairs)
    EXPECT_NE(r.kind, "dropped_components") << "the wrap came out in several pieces";
  return std::move(clean).value();
}

struct Box {
  Vec3 low, high;
};

Box box_of(const TriangleMesh& mesh) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Box b{{inf, inf, inf}, {-inf, -inf, -inf}};
  for (const Vec3& p : mesh.positions) {
    b.low = {std::min(b.low.x, p.x), std::min(b.low.y, p.y), std::min(b.low.z, p.z)};
    b.high = {std::max(b.high.x, p.x), std::max(b.high.y, p.y), std::max(b.high.z, p.z)};
  }
  return b;
}

// The wrap's box is the input's grown by the offset, within a voxel.
void expect_box_grown_by_offset(const WrappedMesh& wrap, Box input) {
  const Box got = box_of(wrap.mesh);
  const double offset = wrap.voxel_size, tolerance = wrap.voxel_size;
  EXPECT_NEAR(got.low.x, input.low.x - offset, tolerance);
  EXPECT_NEAR(got.low.y, input.low.y - offset, tolerance);
  EXPECT_NEAR(got.low.z, input.low.z - offset, tolerance);
  EXPECT_NEAR(got.high.x, input.high.x + offset, tolerance);
  EXPECT_NEAR(got.high.y, input.high.y + offset, tolerance);
  EXPECT_NEAR(got.high.z, input.high.z + offset, tolerance);
}

TEST(VolumetricWrap, OverlappingBoxesBecomeOneClosedGenusZeroSurface) {
  const WrappedMesh wrap = wrap_ok(soup_of_pieces(testing::overlapping_boxes()));
  const CleanMesh clean = clean_wrap(wrap);
  EXPECT_EQ(clean.genus, 0);
  EXPECT_EQ(wrap.dropped_shells, 0);
  EXPECT_GT(shapes::signed_volume(clean.mesh), 8.0);  // the first box alone holds 8
  expect_box_grown_by_offset(wrap, {{0, 0, 0}, {3, 2, 2}});
}

TEST(VolumetricWrap, DumbbellOfThreePiecesIsOneGenusZeroSurfaceOfItsExtent) {
  const WrappedMesh wrap = wrap_ok(soup_of_pieces(testing::dumbbell_pieces()));
  const CleanMesh clean = clean_wrap(wrap);
  EXPECT_EQ(clean.genus, 0);
  EXPECT_EQ(wrap.dropped_shells, 0);
  // The icosphere's vertices are on the unit sphere, its faces a little inside it.
  expect_box_grown_by_offset(wrap, {{-3, -1, -1}, {3, 1, 1}});
}

TEST(VolumetricWrap, BowTieOfTwoBoxesOnOneEdgeIsWrappedIntoOneSurface) {
  const PolygonSoup soup = soup_of_pieces(testing::bow_tie_boxes());
  ASSERT_EQ(clean_mesh(soup).error().code, "mesh_not_manifold");  // what the wrap is for
  const WrappedMesh wrap = wrap_ok(soup);
  const CleanMesh clean = clean_wrap(wrap);
  EXPECT_EQ(clean.genus, 0);  // the offsets of the two boxes overlap along the edge
  expect_box_grown_by_offset(wrap, {{0, 0, 0}, {2, 2, 1}});
}

TEST(VolumetricWrap, OpenCylinderTooShortToCapIsClosedIntoAThickTube) {
  const PolygonSoup soup = testing::soup_of(testing::open_cylinder(1, 1, 12, 48));
  ASSERT_EQ(clean_mesh(soup).error().code, "mesh_open");
  const WrappedMesh wrap = wrap_ok(soup);
  const CleanMesh clean = clean_wrap(wrap);
  // Its openings (radius 1) are far wider than the offset (a voxel, under 0.05 of the
  // diagonal 2.45): the wrap is the surface of a thick-walled tube, a torus.
  EXPECT_EQ(clean.genus, 1);
  expect_box_grown_by_offset(wrap, {{-1, -1, 0}, {1, 1, 1}});
}

TEST(VolumetricWrap, SphereMissingFivePercentOfItsFacesIsClosed) {
  const WrappedMesh wrap = wrap_ok(testing::soup_of(testing::sphere_missing_faces()));
  const CleanMesh clean = clean_wrap(wrap);
  // Each hole is one face (edges of 0.08, inradius 0.023), narrower than twice the offset (a voxel:
  // 0.054 at the default 64 voxels across the diagonal 3.46).
  EXPECT_EQ(clean.genus, 0);
  EXPECT_EQ(wrap.dropped_shells, 0);
}

TEST(VolumetricWrap, DeviationFromASphereIsTheOffsetWithinAVoxel) {
  const TriangleMesh sphere = shapes::icosphere(4);
  const WrappedMesh wrap = wrap_ok(testing::soup_of(sphere));
  const double voxel = 1.0 / WrapOptions{}.resolution;  // relative to the diagonal
  EXPECT_NEAR(wrap.deviation.wrap_to_input_mean, voxel, 0.25 * voxel);
  EXPECT_LE(wrap.deviation.wrap_to_input_max, 2 * voxel);
  EXPECT_NEAR(wrap.deviation.input_to_wrap_mean, voxel, 0.25 * voxel);
  EXPECT_LE(wrap.deviation.input_to_wrap_max, 2 * voxel);
  // And measured independently: every wrap vertex is a voxel outside the unit sphere.
  for (const Vec3& p : wrap.mesh.positions)
    EXPECT_NEAR(norm(p), 1 + wrap.voxel_size, wrap.voxel_size);
  ASSERT_FALSE(wrap.repairs.empty());
  EXPECT_EQ(wrap.repairs[0].kind, "wrapped");
  EXPECT_EQ(wrap.repairs[0].count, wrap.mesh.vertex_count());
}

TEST(VolumetricWrap, PartHiddenDeepInsideIsMeasuredAtItsWholeDepth) {
  // A sphere of radius 0.1 at the centre of the unit sphere: never meshed (it is not exterior),
  // and 0.9 + a voxel from the wrap, 16 voxels deep; the measure once saturated at 4 voxels.
  TriangleMesh inner = shapes::icosphere(3);
  for (Vec3& p : inner.positions) p = 0.1 * p;
  const WrappedMesh wrap = wrap_ok(soup_of_pieces({shapes::icosphere(3), inner}));
  const double voxel = 1.0 / WrapOptions{}.resolution, diagonal = 2 * std::sqrt(3.0);
  const double depth = 0.9 / diagonal + voxel;
  // Fast sweeping's first-order scheme: within a quarter voxel near the wrap (the sphere above),
  // within 5 % this deep (it measured 3.3 % short).
  EXPECT_NEAR(wrap.deviation.input_to_wrap_max, depth, 0.05 * depth);
  // Half the samples are on each sphere (as many triangles each).
  EXPECT_NEAR(wrap.deviation.input_to_wrap_mean, (voxel + depth) / 2, 0.05 * depth);
  EXPECT_NEAR(wrap.deviation.wrap_to_input_mean, voxel, 0.25 * voxel);
  for (const Vec3& p : wrap.mesh.positions) EXPECT_GT(norm(p), 1.0);
}

TEST(VolumetricWrap, CavityOfAClosedShellIsNotMeshed) {
  // The unit sphere's offset has an outer shell and an inner one (the cavity): only the outer
  // one is kept, so the wrap is one shell of positive volume around the sphere.
  const WrappedMesh wrap = wrap_ok(testing::soup_of(shapes::icosphere(3)));
  EXPECT_EQ(wrap.dropped_shells, 0);
  for (const Vec3& p : wrap.mesh.positions) EXPECT_GT(norm(p), 1.0);
  EXPECT_GT(shapes::signed_volume(wrap.mesh), 4.18);  // 4 pi / 3
}

TEST(VolumetricWrap, FarPieceIsDroppedWithItsShareOfTheArea) {
  std::vector<TriangleMesh> pieces{shapes::icosphere(3, 1.0), shapes::icosphere(3, 0.5)};
  for (Vec3& p : pieces[1].positions) p.x += 10;
  const WrappedMesh wrap = wrap_ok(soup_of_pieces(pieces));
  EXPECT_EQ(wrap.dropped_shells, 1);
  // The small sphere's offset holds a fifth of the wrap's area: (0.5 + d)^2 / ((0.5 + d)^2 +
  // (1 + d)^2) with d the offset, 0.118.
  const double d = wrap.voxel_size;
  const double expected = (0.5 + d) * (0.5 + d) / ((0.5 + d) * (0.5 + d) + (1 + d) * (1 + d));
  EXPECT_NEAR(wrap.dropped_area_fraction, expected, 0.02);
  EXPECT_LT(box_of(wrap.mesh).high.x, 2);  // the large sphere is the one kept
  bool reported = false;
  for (const Repair& r : wrap.repairs) reported |= r.kind == "dropped_components" && r.count == 1;
  EXPECT_TRUE(reported);
}

TEST(VolumetricWrap, ResolutionSetsTheVoxelAndTheSize) {
  const PolygonSoup soup = testing::soup_of(shapes::icosphere(4));
  const WrappedMesh coarse = wrap_ok(soup, {.resolution = 48});
  const WrappedMesh fine = wrap_ok(soup, {.resolution = 96});
  EXPECT_DOUBLE_EQ(coarse.voxel_size, 2 * fine.voxel_size);
  // Vertices grow with the square of the resolution: about four times as many.
  EXPECT_NEAR(double(fine.mesh.vertex_count()) / coarse.mesh.vertex_count(), 4.0, 0.6);
}

TEST(VolumetricWrap, SameSoupGivesTheSameWrapBitForBit) {
  const PolygonSoup soup = soup_of_pieces(testing::dumbbell_pieces());
  const WrappedMesh a = wrap_ok(soup), b = wrap_ok(soup);
  ASSERT_EQ(a.mesh.vertex_count(), b.mesh.vertex_count());
  ASSERT_EQ(a.mesh.triangles, b.mesh.triangles);
  for (int v = 0; v < a.mesh.vertex_count(); ++v) {
    EXPECT_EQ(a.mesh.positions[v].x, b.mesh.positions[v].x);
    EXPECT_EQ(a.mesh.positions[v].y, b.mesh.positions[v].y);
    EXPECT_EQ(a.mesh.positions[v].z, b.mesh.positions[v].z);
  }
}

TEST(VolumetricWrap, SoupWithoutAreaIsRefused) {
  PolygonSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}};
  soup.faces = {{0, 1}};
  EXPECT_EQ(wrap_soup(soup).error().code, "mesh_no_area");
}

}  // namespace
}  // namespace reebdex
