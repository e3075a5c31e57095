// The rigid descriptor's placement and voxel function: the surface frame (centroid and root mean
// square radius) against closed forms, the capped squared distance transform against brute
// force, and the rasterised indicator and Gaussian of a square lying on voxel centres.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/signatures/surface_frame.h"
#include "core/signatures/surface_voxel_field.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

// The square [-h, h]^2 at height z, two triangles.
TriangleMesh square(double h, double z) {
  return {{{-h, -h, z}, {h, -h, z}, {h, h, z}, {-h, h, z}}, {{0, 1, 2}, {0, 2, 3}}};
}

TEST(SurfaceFrame, OfASquareIsItsCentreAndClosedFormRadius) {
  // Over [-1, 1]^2 the mean of x^2 + y^2 is 2 / 3.
  const auto frame = surface_frame(
      shapes::transformed(square(1, 0), shapes::rotation_matrix({1, 2, 3}, 0.7), {4, -5, 6}, 2.5));
  ASSERT_TRUE(frame);
  EXPECT_NEAR(frame->centroid.x, 4, 1e-12);
  EXPECT_NEAR(frame->centroid.y, -5, 1e-12);
  EXPECT_NEAR(frame->centroid.z, 6, 1e-12);
  EXPECT_NEAR(frame->area, 4 * 2.5 * 2.5, 1e-12);
  EXPECT_NEAR(frame->rms_radius, 2.5 * std::sqrt(2.0 / 3), 1e-12);
}

TEST(SurfaceFrame, WeighsBySurfaceAreaNotByVertices) {
  // A large square and a small one far away: the centroid is the area-weighted mean of theirs.
  TriangleMesh mesh = square(1, 0);
  const TriangleMesh small = square(0.5, 10);
  for (const Vec3& p : small.positions) mesh.positions.push_back(p);
  for (const Triangle& t : small.triangles)
    mesh.triangles.push_back({t[0] + 4, t[1] + 4, t[2] + 4});
  const auto frame = surface_frame(mesh);
  ASSERT_TRUE(frame);
  EXPECT_NEAR(frame->centroid.z, 10 * 1.0 / 5, 1e-12);  // areas 4 and 1
}

TEST(SurfaceFrame, NoneWithoutArea) {
  EXPECT_FALSE(surface_frame(TriangleMesh{}));
  EXPECT_FALSE(surface_frame(TriangleMesh{{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, {{0, 1, 2}}}));
  EXPECT_FALSE(surface_frame(TriangleMesh{{{1, 2, 3}, {1, 2, 3}, {1, 2, 3}}, {{0, 1, 2}}}));
}

TEST(SquaredDistanceTransform, IsTheCappedBruteForceDistance) {
  constexpr int size = 13;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 4; ++trial) {
    std::vector<char> marked(size * size * size, 0);
    std::vector<std::array<int, 3>> marks;
    for (int m = 0; m < 1 + trial * 3; ++m) {
      const std::array<int, 3> v{int(rng() % size), int(rng() % size), int(rng() % size)};
      marked[(v[2] * size + v[1]) * size + v[0]] = 1;
      marks.push_back(v);
    }
    for (float cap : {5.0f, 20.0f, 3.0f * size * size}) {
      const std::vector<float> d = squared_distance_transform(marked, size, cap);
      for (int k = 0; k < size; ++k)
        for (int j = 0; j < size; ++j)
          for (int i = 0; i < size; ++i) {
            float best = cap;
            for (const auto& v : marks)
              best = std::min(best, float((i - v[0]) * (i - v[0]) + (j - v[1]) * (j - v[1]) +
                                          (k - v[2]) * (k - v[2])));
            ASSERT_EQ(d[(k * size + j) * size + i], best) << i << " " << j << " " << k;
          }
    }
  }
  EXPECT_EQ(squared_distance_transform(std::vector<char>(size * size * size, 0), size, 9)[100], 9);
}

// The square spans voxel centres 4..12 in x and y in the slice k = 8 of a 17-voxel cube.
VoxelPlacement unit_voxels() {
  VoxelPlacement placement;
  placement.size = 17;
  placement.voxels_per_unit = 1;
  return placement;  // origin 0 at the centre voxel (8, 8, 8)
}

TEST(SurfaceVoxelField, MarksTheVoxelsTheSurfaceCrosses) {
  const VoxelField field =
      surface_voxel_field(square(4, 0), unit_voxels(), VoxelFunction::surface, 1);
  for (int k = 0; k < 17; ++k)
    for (int j = 0; j < 17; ++j)
      for (int i = 0; i < 17; ++i) {
        const bool inside = k == 8 && i >= 4 && i <= 12 && j >= 4 && j <= 12;
        ASSERT_EQ(field.at(i, j, k), inside ? 1.0f : 0.0f) << i << " " << j << " " << k;
      }
  EXPECT_DOUBLE_EQ(field.sample({8, 8, 8.25}), 0.75);  // trilinear between slices 8 and 9
  EXPECT_EQ(field.sample({8, 8, -0.1}), 0.0);          // outside the cube
}

TEST(SurfaceVoxelField, GaussianOfTheDistanceToTheSurface) {
  const double width = 1.5;
  const VoxelField field =
      surface_voxel_field(square(4, 0), unit_voxels(), VoxelFunction::gaussian_distance, width);
  EXPECT_EQ(field.at(8, 8, 8), 1.0f);
  for (int dz = 1; dz <= 8; ++dz)
    EXPECT_FLOAT_EQ(field.at(6, 10, 8 + dz),
                    dz * dz < 14 * width * width ? float(std::exp(-dz * dz / (width * width))) : 0)
        << dz;
  // Beyond the square's edge (x = 12) and above it: distance^2 = 2^2 + 1^2.
  EXPECT_FLOAT_EQ(field.at(14, 8, 9), float(std::exp(-5 / (width * width))));
  EXPECT_EQ(field.at(0, 0, 0), 0.0f);  // farther than the Gaussian's table
}

TEST(SurfaceVoxelField, LeavesOutWhatLiesOutsideTheCube) {
  // A square far outside, and a huge triangle whose corner is far away but which crosses the cube.
  TriangleMesh mesh = square(1, 100);
  mesh.positions.insert(mesh.positions.end(), {{-1e6, 0, 0}, {3, -2, 0}, {3, 2, 0}});
  mesh.triangles.push_back({4, 5, 6});
  const VoxelField field = surface_voxel_field(mesh, unit_voxels(), VoxelFunction::surface, 1);
  EXPECT_EQ(field.at(8, 8, 8), 1.0f);  // on the huge triangle
  EXPECT_EQ(field.at(11, 8, 8), 1.0f);
  EXPECT_EQ(field.at(12, 8, 8), 0.0f);  // beyond its edge x = 3
  EXPECT_EQ(field.at(8, 8, 16), 0.0f);
}

}  // namespace
}  // namespace reebdex
