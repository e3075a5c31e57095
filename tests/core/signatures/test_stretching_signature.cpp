// The stretching signature against shapes whose lambda is known in closed form (paper §4.1):
// a flat disk gives lambda = 1, a cone of radius r and height h gives r / sqrt(r^2 + h^2).
#include <gtest/gtest.h>

#include <cmath>

#include "core/geodesics/fast_marching.h"
#include "core/signatures/stretching_signature.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

std::vector<double> distances_from_vertex_0(const TriangleMesh& mesh) {
  const int source = 0;
  return geodesic_distances(mesh, std::span<const int>(&source, 1));
}

double rho(int k) {
  return double(k + 1) / kSignatureSamples;
}

TEST(StretchingSignature, FlatDiskWithExactDistanceIsOne) {
  const TriangleMesh disk = shapes::flat_disk(48, 6, 1.0);
  std::vector<double> f;
  for (const Vec3& p : disk.positions) f.push_back(norm(p));
  const Signature s = stretching_signature(disk, f, {0.0, 1.0, ChartType::disk});
  // Near the centre the rings are coarse polygons (6 sides for the first: lambda = 0.83 there);
  // from rho = 0.1 (ring 5, 30 sides) the chords lose under 1 % of the area.
  for (int k = 0; k < kSignatureSamples; ++k) {
    if (rho(k) >= 0.1) {
      EXPECT_NEAR(s[k], 1.0, 0.01) << "rho " << rho(k);
    }
  }
}

TEST(StretchingSignature, FlatDiskWithFastMarchingIsWithinTwoPercent) {
  const TriangleMesh disk = shapes::flat_disk(48, 6, 1.0);
  const std::vector<double> f = distances_from_vertex_0(disk);
  const Signature s = stretching_signature(disk, f, {0.0, 1.0, ChartType::disk});
  for (int k = 0; k < kSignatureSamples; ++k)
    if (rho(k) >= 0.1) {
      EXPECT_NEAR(s[k], 1.0, 0.02) << "rho " << rho(k);
    }
}

struct ConeCase {
  double radius, height;
};

void PrintTo(const ConeCase& c, std::ostream* out) {
  *out << "r=" << c.radius << " h=" << c.height;
}

class ConeSignature : public ::testing::TestWithParam<ConeCase> {};

TEST_P(ConeSignature, IsSineOfHalfApexAngle) {
  const auto [r, h] = GetParam();
  const TriangleMesh cone = shapes::cone(r, h, 48, 256);
  const std::vector<double> f = distances_from_vertex_0(cone);
  const double slant = std::sqrt(r * r + h * h);
  const Signature s = stretching_signature(cone, f, {0.0, slant, ChartType::disk});
  const double expected = r / slant;
  for (int k = 0; k < kSignatureSamples; ++k)
    if (rho(k) >= 0.2) {
      EXPECT_NEAR(s[k] / expected, 1.0, 0.03) << "rho " << rho(k);
    }
}

// Half apex angles of about 63, 45 and 18 degrees.
INSTANTIATE_TEST_SUITE_P(ThreeApexAngles, ConeSignature,
                         ::testing::Values(ConeCase{1.0, 0.5}, ConeCase{1.0, 1.0},
                                           ConeCase{1.0, 3.0}),
                         [](const auto& info) {
                           return "height" + std::to_string(int(info.param.height * 10)) + "tenths";
                         });

TEST(StretchingSignature, FlatAnnulusMatchesItsClosedForm) {
  // A flat annulus between radii 1 and 2, rho from the inner circle: A(rho) = pi((1+rho)^2 - 1),
  // so lambda = 1 with the annulus normalisation (span 1).
  const TriangleMesh disk = shapes::flat_disk(60, 6, 2.0);
  TriangleMesh ring;
  ring.positions = disk.positions;
  for (const Triangle& t : disk.triangles) {
    const Vec3 c = (disk.positions[t[0]] + disk.positions[t[1]] + disk.positions[t[2]]) * (1.0 / 3);
    if (norm(c) > 1.0) ring.triangles.push_back(t);
  }
  std::vector<double> f;
  for (const Vec3& p : ring.positions) f.push_back(norm(p));
  const Signature s = stretching_signature(ring, f, {1.0, 2.0, ChartType::annulus});
  for (int k = 4; k < kSignatureSamples; ++k) EXPECT_NEAR(s[k], 1.0, 0.03) << "rho " << rho(k);
}

}  // namespace
}  // namespace reebdex
