// The spherical harmonic descriptor (Kazhdan et al. 2003), the rigid term's candidate: a sphere's
// energy is in degree 0 on the spheres its surface crosses; rotated, translated, scaled and
// renumbered copies get the same descriptor within the voxels' resampling; different shapes (and
// one shape in two poses: the term is rigid) are farther apart than that; soups, duplicated and
// open surfaces are described as they are; a mesh without area is refused; threads can compute
// it at once.
//
// Tolerances were measured (printed by the tests) and given a margin: see each test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <thread>

#include "core/matching/spherical_harmonic_distance.h"
#include "core/signatures/spherical_harmonic_descriptor.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

std::vector<float> descriptor(const TriangleMesh& mesh, const SphericalHarmonicOptions& o = {}) {
  auto result = spherical_harmonic_descriptor(mesh, o);
  EXPECT_TRUE(result) << result.error().code << ": " << result.error().message;
  return result ? *result : std::vector<float>{};
}

double length(const std::vector<float>& d) {
  return spherical_harmonic_distance(d, std::vector<float>(d.size(), 0.0f));
}

TEST(SphericalHarmonicDescriptor, HasAValuePerSphereAndDegree) {
  SphericalHarmonicOptions o;
  EXPECT_EQ(descriptor(shapes::icosphere(2), o).size(),
            std::size_t(o.spheres * (o.max_degree + 1)));
  o.spheres = 8, o.max_degree = 4, o.sphere_samples = 16;
  EXPECT_EQ(descriptor(shapes::icosphere(2), o).size(), 8u * 5u);
}

// The unit sphere's root mean square radius is 1: its surface lies at half the cube's half side,
// 16 voxels from the centre in a cube of 64, where sphere s is at s + 1/2 voxels (of 32). The
// Gaussian of width 2 falls below 1e-6 within sqrt(56) < 7.5 voxels of the marked voxels, which are
// within a voxel of the surface: spheres 0..6 and 25..31 see none of it. Where the function is
// not negligible it is nearly constant on each sphere (the voxels' staircase is not round).
TEST(SphericalHarmonicDescriptor, OfASphereIsInDegreeZeroOnTheSpheresItCrosses) {
  SphericalHarmonicOptions o;
  o.grid = 64, o.grid_radius = 2, o.spheres = 32, o.gaussian_width = 2;
  const std::vector<float> d = descriptor(shapes::icosphere(5), o);
  const int degrees = o.max_degree + 1;
  double largest = 0;
  for (int s = 0; s < o.spheres; ++s) largest = std::max(largest, double(d[s * degrees]));
  // Where the function falls off across the surface its slope is steep, and the staircase's
  // half voxel is a larger part of it: measured degrees >= 1 / degree 0 at most 0.069 on the 4
  // spheres above half the largest degree 0, 0.164 on the 7 above a tenth.
  double worst_near = 0, worst_band = 0;
  int near = 0, band = 0;
  for (int s = 0; s < o.spheres; ++s) {
    double higher = 0;
    for (int l = 1; l < degrees; ++l) higher += double(d[s * degrees + l]) * d[s * degrees + l];
    higher = std::sqrt(higher);
    const double zero = d[s * degrees];
    if (s < 7 || s > 24) {
      EXPECT_LT(zero, 1e-6 * largest) << "sphere " << s;
      EXPECT_LT(higher, 1e-6 * largest) << "sphere " << s;
    }
    if (zero > 0.5 * largest) ++near, worst_near = std::max(worst_near, higher / zero);
    if (zero > 0.1 * largest) ++band, worst_band = std::max(worst_band, higher / zero);
  }
  std::printf(
      "sphere: degrees >= 1 / degree 0 at most %.4f on %d spheres above half the largest "
      "degree 0, %.4f on %d above a tenth\n",
      worst_near, near, worst_band, band);
  EXPECT_GE(near, 3);
  EXPECT_LT(worst_near, 0.1);
  EXPECT_LT(worst_band, 0.25);
}

// A shape with one limb, so nothing about it is symmetric by chance, moved every way.
TEST(SphericalHarmonicDescriptor, InvariantToRotationTranslationScaleAndRenumbering) {
  const TriangleMesh shape = shapes::body_with_limbs(1, 12);
  const std::vector<float> d = descriptor(shape);
  double worst = 0;
  const struct {
    Vec3 axis;
    double angle, scale;
    Vec3 translation;
  } moves[] = {{{1, 2, 3}, 1.1, 0.37, {5, -3, 2}},
               {{0, 0, 1}, 2.0, 12.5, {-40, 0, 7}},
               {{-1, 0.5, 0.2}, 0.4, 1.0, {0, 0, 0}}};
  for (const auto& m : moves) {
    const TriangleMesh moved =
        shapes::renumbered(shapes::transformed(shape, shapes::rotation_matrix(m.axis, m.angle),
                                               m.translation, m.scale),
                           7);
    worst = std::max(worst, spherical_harmonic_distance(d, descriptor(moved)) / length(d));
  }
  std::printf("moved copies: distance / length at most %.4f\n", worst);
  EXPECT_LT(worst, 0.08);  // measured 0.048: the voxels' resampling of the moved surface
}

// Scaled by powers of two, a mesh gives the same bits however large or small: 1e-300 across, its
// areas would underflow; 1e300 across, overflow.
TEST(SphericalHarmonicDescriptor, TheSameAtEveryScaleADoubleHolds) {
  const TriangleMesh shape = shapes::body_with_limbs(1, 8);
  const std::vector<float> d = descriptor(shape);
  const auto identity = shapes::rotation_matrix({0, 0, 1}, 0);
  for (double scale : {0x1p-1000, 0x1p-20, 0x1p40, 0x1p1000})
    EXPECT_EQ(descriptor(shapes::transformed(shape, identity, {}, scale)), d) << scale;
}

TEST(SphericalHarmonicDescriptor, OtherShapesAndPosesAreFartherThanAMovedCopy) {
  const TriangleMesh one_limb = shapes::body_with_limbs(1, 12);
  const std::vector<float> d = descriptor(one_limb);
  const std::vector<float> moved = descriptor(
      shapes::transformed(one_limb, shapes::rotation_matrix({1, 2, 3}, 1.1), {5, -3, 2}, 0.37));
  const double noise = spherical_harmonic_distance(d, moved);
  const double four_limbs =
      spherical_harmonic_distance(d, descriptor(shapes::body_with_limbs(4, 12)));
  const double torus = spherical_harmonic_distance(d, descriptor(shapes::uv_torus(48, 24, 2, 0.6)));
  // The same body with its limb straight or bent at the elbow: a rigid descriptor tells them
  // apart (the intrinsic terms are the ones that do not).
  const auto straight =
      descriptor(shapes::body_with_bent_limb(0, shapes::LimbProfile::cylinder, 12));
  const auto bent = descriptor(shapes::body_with_bent_limb(90, shapes::LimbProfile::cylinder, 12));
  const double poses = spherical_harmonic_distance(straight, bent);
  std::printf("moved copy %.4f, four limbs %.4f, torus %.4f, two poses %.4f\n", noise, four_limbs,
              torus, poses);
  // Measured: moved copy 0.048, four limbs 0.76, torus 0.74, two poses 0.17 (one limb of five
  // parts moved).
  EXPECT_GT(four_limbs, 8 * noise);
  EXPECT_GT(torus, 8 * noise);
  EXPECT_GT(poses, 2 * noise);
}

// The triangles as a soup (every triangle with corners of its own), each twice, and with a
// triangle of no area: the same voxels, the same descriptor.
TEST(SphericalHarmonicDescriptor, DescribesASoupAsTheMeshItsTrianglesMake) {
  const TriangleMesh mesh = shapes::body_with_limbs(2, 10);
  TriangleMesh soup;
  for (int copy = 0; copy < 2; ++copy)
    for (const Triangle& t : mesh.triangles) {
      const int first = soup.vertex_count();
      for (int c : t) soup.positions.push_back(mesh.positions[c]);
      soup.triangles.push_back({first, first + 1, first + 2});
    }
  soup.triangles.push_back({0, 0, 0});
  EXPECT_EQ(descriptor(soup), descriptor(mesh));
}

TEST(SphericalHarmonicDescriptor, DescribesOpenSurfacesAndSeparateParts) {
  const std::vector<float> cone = descriptor(shapes::cone(1, 2, 12, 48));
  const std::vector<float> disk = descriptor(shapes::flat_disk(10, 6, 1));
  EXPECT_GT(length(cone), 0);
  EXPECT_GT(length(disk), 0);
  EXPECT_GT(spherical_harmonic_distance(cone, disk), 0.1 * length(cone));
  // Two spheres side by side: not the descriptor of one.
  TriangleMesh pair = shapes::icosphere(3);
  const TriangleMesh other = shapes::transformed(
      shapes::icosphere(3), shapes::rotation_matrix({0, 0, 1}, 0), {3, 0, 0}, 1);
  const int offset = pair.vertex_count();
  pair.positions.insert(pair.positions.end(), other.positions.begin(), other.positions.end());
  for (const Triangle& t : other.triangles)
    pair.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const std::vector<float> one = descriptor(shapes::icosphere(3));
  EXPECT_GT(spherical_harmonic_distance(descriptor(pair), one), 0.1 * length(one));
}

TEST(SphericalHarmonicDescriptor, RefusesAMeshWithoutArea) {
  const TriangleMesh meshes[] = {
      TriangleMesh{}, TriangleMesh{{{1, 2, 3}, {1, 2, 3}, {1, 2, 3}}, {{0, 1, 2}, {2, 1, 0}}},
      TriangleMesh{{{0, 0, 0}, {1, 1, 1}, {3, 3, 3}}, {{0, 1, 2}}},  // collinear
  };
  for (const TriangleMesh& mesh : meshes) {
    const auto result = spherical_harmonic_descriptor(mesh);
    ASSERT_FALSE(result);
    EXPECT_EQ(result.error().code, "rigid_descriptor_failed");
  }
}

TEST(SphericalHarmonicDescriptor, RefusesOptionsOutOfRange) {
  const TriangleMesh sphere = shapes::icosphere(2);
  SphericalHarmonicOptions too_high;
  too_high.max_degree = too_high.sphere_samples / 2;  // beyond what the samples resolve
  SphericalHarmonicOptions no_grid;
  no_grid.grid = 0;
  SphericalHarmonicOptions wide;
  wide.gaussian_width = 5;  // its table of squared distances would not fit a byte
  for (const auto& o : {too_high, no_grid, wide}) {
    const auto result = spherical_harmonic_descriptor(sphere, o);
    ASSERT_FALSE(result);
    EXPECT_EQ(result.error().code, "rigid_descriptor_failed");
  }
}

// Each descriptor makes and destroys an FFTW plan: under the planner's lock, threads can run
// them side by side and get what one thread gets.
TEST(SphericalHarmonicDescriptor, ThreadsComputeTheSameDescriptors) {
  const TriangleMesh shapes_[] = {shapes::body_with_limbs(1, 8), shapes::body_with_limbs(3, 8),
                                  shapes::uv_torus(32, 16, 2, 0.5)};
  std::vector<std::vector<float>> alone;
  for (const TriangleMesh& m : shapes_) alone.push_back(descriptor(m));
  std::vector<std::vector<float>> results(2 * 3 * 4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 3 * 4; ++i) results[t * 12 + i] = descriptor(shapes_[i % 3]);
    });
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < results.size(); ++i) EXPECT_EQ(results[i], alone[i % 3]) << i;
}

}  // namespace
}  // namespace reebdex
