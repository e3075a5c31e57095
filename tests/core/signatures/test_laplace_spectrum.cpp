// The Laplace-Beltrami spectrum against the sphere's closed form, and its invariance: rigid
// motion, scaling and renumbering change it by rounding only, a bent limb by far less than a
// different shape does.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/signatures/laplace_spectrum.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

std::vector<double> spectrum_of(const TriangleMesh& mesh, int count = 30) {
  auto s = laplace_beltrami_spectrum(mesh, count);
  EXPECT_TRUE(s.ok()) << s.error().message;
  return s.ok() ? *s : std::vector<double>(count, 0.0);
}

// The largest relative difference between two spectra of the same length.
double worst_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]) / std::max(std::abs(a[i]), 1e-300));
  return worst;
}

// Mean of |log(a_i / b_i)|: how far apart two spectra are whatever their magnitude.
double mean_log_ratio(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += std::abs(std::log(a[i] / b[i]));
  return sum / a.size();
}

// On the unit sphere the eigenvalues are l(l+1), l = 1, 2, ..., each 2l+1 times; the spectrum
// is of the sphere scaled to unit area (its area is 4 pi), so it is 4 pi l(l+1).
TEST(LaplaceSpectrum, UnitIcosphereHasTheSpheresEigenvaluesWithTheirMultiplicities) {
  const TriangleMesh sphere = shapes::icosphere(5);  // 10242 vertices
  ASSERT_EQ(sphere.vertex_count(), 10242);
  const std::vector<double> spectrum = spectrum_of(sphere, 25);
  ASSERT_EQ(spectrum.size(), 25u);
  std::size_t i = 0;
  for (int l = 1; i < spectrum.size(); ++l)
    for (int m = 0; m < 2 * l + 1 && i < spectrum.size(); ++m, ++i) {
      const double expected = l * (l + 1.0);
      EXPECT_NEAR(spectrum[i] / (4 * std::numbers::pi), expected, 0.01 * expected)
          << "eigenvalue " << i + 1 << " (l = " << l << ")";
    }
}

TEST(LaplaceSpectrum, IsAscendingAndPositive) {
  const std::vector<double> spectrum = spectrum_of(shapes::body_with_limbs(4, 8));
  ASSERT_EQ(spectrum.size(), 30u);
  EXPECT_GT(spectrum.front(), 0);
  EXPECT_TRUE(std::is_sorted(spectrum.begin(), spectrum.end()));
}

class SpectrumInvariance : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    straight_ = new TriangleMesh(shapes::body_with_bent_limb(0, shapes::LimbProfile::cylinder, 12));
    reference_ = new std::vector<double>(spectrum_of(*straight_));
  }
  static void TearDownTestSuite() {
    delete straight_;
    delete reference_;
  }
  static TriangleMesh* straight_;
  static std::vector<double>* reference_;
};
TriangleMesh* SpectrumInvariance::straight_ = nullptr;
std::vector<double>* SpectrumInvariance::reference_ = nullptr;

TEST_F(SpectrumInvariance, RigidMotionChangesItByRoundingOnly) {
  const auto moved =
      shapes::transformed(*straight_, shapes::rotation_matrix({1, 2, 3}, 0.7), {5, -3, 2}, 1);
  EXPECT_LT(worst_relative_difference(*reference_, spectrum_of(moved)), 1e-6);
}

TEST_F(SpectrumInvariance, ScalingByOneHundredthAndOneHundredChangesItByRoundingOnly) {
  for (double scale : {0.01, 100.0}) {
    const auto scaled =
        shapes::transformed(*straight_, shapes::rotation_matrix({0, 0, 1}, 0), {0, 0, 0}, scale);
    EXPECT_LT(worst_relative_difference(*reference_, spectrum_of(scaled)), 1e-6) << scale;
  }
}

TEST_F(SpectrumInvariance, RenumberingChangesItByRoundingOnly) {
  EXPECT_LT(worst_relative_difference(*reference_, spectrum_of(shapes::renumbered(*straight_, 7))),
            1e-6);
}

// Bending the limb by 90 degrees keeps it nearly isometric: its spectrum moves, but by a small
// fraction of the distance to a body with a fourth limb (the margins are in the messages).
TEST_F(SpectrumInvariance, BentLimbMovesItFarLessThanADifferentShape) {
  const auto bent = shapes::body_with_bent_limb(90, shapes::LimbProfile::cylinder, 12);
  const auto tapered = shapes::body_with_bent_limb(0, shapes::LimbProfile::tapered, 12);
  const auto four_limbs = shapes::body_with_limbs(4, 12);
  const double bend = mean_log_ratio(*reference_, spectrum_of(bent));
  const double taper = mean_log_ratio(*reference_, spectrum_of(tapered));
  const double other = mean_log_ratio(*reference_, spectrum_of(four_limbs));
  std::printf(
      "mean |log ratio| from the straight limb: bent 90 degrees %.4f, tapered limb %.4f, "
      "four limbs %.4f\n",
      bend, taper, other);
  EXPECT_LT(bend * 4, taper) << "bent " << bend << ", tapered limb " << taper;
  EXPECT_LT(bend * 4, other) << "bent " << bend << ", four limbs " << other;
}

TEST(LaplaceSpectrum, TooFewVerticesIsAnError) {
  const auto tiny = laplace_beltrami_spectrum(shapes::icosphere(0), 30);  // 12 vertices
  ASSERT_FALSE(tiny.ok());
  EXPECT_EQ(tiny.error().code, "spectrum_failed");
}

// A simplification can leave a face of zero area: it is left out, not a failure, and the rest
// of the surface gives nearly the same spectrum.
TEST(LaplaceSpectrum, FaceWithoutAreaIsLeftOut) {
  const TriangleMesh sphere = shapes::icosphere(3);
  TriangleMesh flattened = sphere;
  const Triangle t = flattened.triangles[0];
  flattened.positions[t[2]] = 0.5 * (flattened.positions[t[0]] + flattened.positions[t[1]]);
  const auto with_flat_face = laplace_beltrami_spectrum(flattened, 10);
  ASSERT_TRUE(with_flat_face.ok()) << with_flat_face.error().message;
  EXPECT_LT(worst_relative_difference(spectrum_of(sphere, 10), *with_flat_face), 0.05);
}

// A vertex in no face (a simplification's leftover) is left out, not a zero row that would make
// the factorisation fail (two realworld models did).
TEST(LaplaceSpectrum, VertexInNoFaceIsLeftOut) {
  const TriangleMesh sphere = shapes::icosphere(2);
  TriangleMesh with_stray = sphere;
  with_stray.positions.insert(with_stray.positions.begin(), Vec3{5, 5, 5});
  for (Triangle& t : with_stray.triangles)
    for (int& v : t) ++v;
  const auto spectrum = laplace_beltrami_spectrum(with_stray, 10);
  ASSERT_TRUE(spectrum.ok()) << spectrum.error().message;
  EXPECT_LT(worst_relative_difference(spectrum_of(sphere, 10), *spectrum), 1e-9);
}

// A sliver whose angle is 1e-12 radians puts a cotangent of 1e12 beside ones of 1; flat caps
// (angles e, e, pi - 2e) of every flatness around the clamp (1e-6 rad) give +c, +c, -c. The
// factorisation succeeds, every eigenvalue kept is positive and the spectrum barely moves. (The
// earlier clamp of each cotangent alone passes this too: its negative eigenvalue lies far from
// the shift, where the solver never looks; surface_spectrum refuses one that comes near.)
TEST(LaplaceSpectrum, SliversAndFlatCapsGiveAPositiveSpectrumCloseToTheSpheres) {
  const TriangleMesh sphere = shapes::icosphere(3);
  const std::vector<double> reference = spectrum_of(sphere, 10);
  for (double flatness : {1e-12, 3e-7, 9e-7, 1.1e-6, 1e-4}) {
    TriangleMesh cap = sphere;
    const Triangle t = cap.triangles[0];
    const Vec3 mid = 0.5 * (cap.positions[t[0]] + cap.positions[t[1]]);
    cap.positions[t[2]] = mid + flatness * (cap.positions[t[2]] - mid);
    const auto spectrum = laplace_beltrami_spectrum(cap, 10);
    ASSERT_TRUE(spectrum.ok()) << flatness << ": " << spectrum.error().message;
    EXPECT_GT(spectrum->front(), 0) << flatness;
    EXPECT_LT(worst_relative_difference(reference, *spectrum), 0.05) << flatness;
  }
}

// Two pieces (a sphere and a copy far away) have two zero eigenvalues: refused, not stored with
// a zero among the values.
TEST(LaplaceSpectrum, SurfaceInTwoPiecesIsRefused) {
  TriangleMesh two = shapes::icosphere(2);
  const int n = two.vertex_count();
  const TriangleMesh other = shapes::icosphere(2);
  for (const Vec3& p : other.positions) two.positions.push_back(p + Vec3{5, 0, 0});
  for (Triangle t : other.triangles) two.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});
  const auto spectrum = laplace_beltrami_spectrum(two, 10);
  ASSERT_FALSE(spectrum.ok());
  EXPECT_EQ(spectrum.error().code, "spectrum_failed");
  EXPECT_NE(spectrum.error().message.find("one piece"), std::string::npos)
      << spectrum.error().message;
}

// The deadline is checked at every solve: a time limit reached during the iteration stops it.
TEST(LaplaceSpectrum, DeadlineReachedDuringTheIterationStopsIt) {
  std::atomic<int> checks = 0;
  const auto stopped = laplace_beltrami_spectrum(
      shapes::icosphere(4), 20, AnalysisDeadline::after(0, [&] { return ++checks > 10; }));
  ASSERT_FALSE(stopped.ok());
  EXPECT_EQ(stopped.error().code, "analysis_cancelled");
  EXPECT_GT(checks.load(), 10);
}

TEST(LaplaceSpectrum, PassedDeadlineStopsIt) {
  const auto stopped = laplace_beltrami_spectrum(shapes::icosphere(3), 10,
                                                 AnalysisDeadline::after(0, [] { return true; }));
  ASSERT_FALSE(stopped.ok());
  EXPECT_EQ(stopped.error().code, "analysis_cancelled");
}

}  // namespace
}  // namespace reebdex
