// The spherical harmonic transform under the rigid descriptor: Fejer's quadrature weights, the
// orthonormal associated Legendre functions against their closed forms, and the per-degree
// energies of functions whose expansion is known (a harmonic's energy is all in its degree) or
// whose energies cannot depend on a rotation.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>

#include "core/signatures/spherical_harmonic_energies.h"

namespace reebdex {
namespace {

constexpr double pi = std::numbers::pi;

double colatitude(int j, int n) {
  return pi * (j + 0.5) / n;
}

TEST(FejerWeights, IntegrateEveryPolynomialBelowTheirCount) {
  for (int n : {8, 32, 64}) {
    const std::vector<double> w = fejer_weights(n);
    for (int degree = 0; degree < n; ++degree) {
      double sum = 0;
      for (int j = 0; j < n; ++j) sum += w[j] * std::pow(std::cos(colatitude(j, n)), degree);
      const double exact = degree % 2 == 1 ? 0.0 : 2.0 / (degree + 1);
      EXPECT_NEAR(sum, exact, 1e-12) << "n " << n << ", x^" << degree;
    }
  }
}

TEST(NormalisedLegendre, MatchesTheClosedFormsOfLowDegrees) {
  for (double x : {-1.0, -0.6, 0.0, 0.3, 0.95, 1.0}) {
    const double s = std::sqrt(1 - x * x);
    const std::vector<double> p = normalised_legendre(2, x);
    ASSERT_EQ(p.size(), 6u);
    EXPECT_NEAR(p[0], 1 / std::sqrt(4 * pi), 1e-15);                          // l 0
    EXPECT_NEAR(p[1], std::sqrt(3 / (4 * pi)) * x, 1e-15);                    // l 1, m 0
    EXPECT_NEAR(p[2], -std::sqrt(3 / (8 * pi)) * s, 1e-15);                   // l 1, m 1
    EXPECT_NEAR(p[3], std::sqrt(5 / (4 * pi)) * (3 * x * x - 1) / 2, 1e-15);  // l 2, m 0
    EXPECT_NEAR(p[4], -std::sqrt(15 / (8 * pi)) * x * s, 1e-15);              // l 2, m 1
    EXPECT_NEAR(p[5], std::sqrt(15 / (32 * pi)) * s * s, 1e-15);              // l 2, m 2
  }
}

// Over the sphere, P_lm P_l'm e^{i m phi} e^{-i m phi} integrates to 1 when l = l', else 0.
TEST(NormalisedLegendre, OrthonormalUpToDegreeSixteen) {
  constexpr int n = 64, degree = 16;
  const std::vector<double> w = fejer_weights(n);
  std::vector<std::vector<double>> p;
  for (int j = 0; j < n; ++j) p.push_back(normalised_legendre(degree, std::cos(colatitude(j, n))));
  auto at = [](int l, int m) { return l * (l + 1) / 2 + m; };
  for (int m = 0; m <= degree; ++m)
    for (int l = m; l <= degree; ++l)
      for (int k = m; k <= degree; ++k) {
        double sum = 0;
        for (int j = 0; j < n; ++j) sum += 2 * pi * w[j] * p[j][at(l, m)] * p[j][at(k, m)];
        EXPECT_NEAR(sum, l == k ? 1.0 : 0.0, 1e-12) << "l " << l << " l' " << k << " m " << m;
      }
}

// Re Y_lm = P_lm(cos theta) cos(m phi) = (Y_lm + (-1)^m Y_l(-m)) / 2 for m > 0: energy sqrt(1/2),
// all of it in degree l. A constant c: energy c sqrt(4 pi), all in degree 0.
TEST(SphericalHarmonicEnergies, PutAHarmonicsEnergyInItsDegree) {
  constexpr int n = 64, degree = 16;
  struct Harmonic {
    int l, m;
  };
  const Harmonic harmonics[] = {{1, 0}, {3, 2}, {7, 7}, {12, 5}, {16, 16}, {16, 1}};
  const int spheres = 1 + int(std::size(harmonics));
  SphericalHarmonicEnergies transform(spheres, n, degree);
  std::span<double> samples = transform.samples();
  for (int j = 0; j < n; ++j) {
    const std::vector<double> p = normalised_legendre(degree, std::cos(colatitude(j, n)));
    for (int k = 0; k < n; ++k) {
      const double phi = 2 * pi * k / n;
      samples[std::size_t(j) * n + k] = 2.5;
      for (int h = 0; h < spheres - 1; ++h) {
        const auto [l, m] = harmonics[h];
        samples[(std::size_t(h + 1) * n + j) * n + k] = p[l * (l + 1) / 2 + m] * std::cos(m * phi);
      }
    }
  }
  const std::vector<double> e = transform.energies();
  ASSERT_EQ(e.size(), std::size_t(spheres) * (degree + 1));
  for (int l = 0; l <= degree; ++l)
    EXPECT_NEAR(e[l], l == 0 ? 2.5 * std::sqrt(4 * pi) : 0.0, 1e-12) << "constant, degree " << l;
  for (int h = 0; h < spheres - 1; ++h)
    for (int l = 0; l <= degree; ++l) {
      const double expected = l != harmonics[h].l   ? 0.0
                              : harmonics[h].m == 0 ? 1.0
                                                    : std::sqrt(0.5);
      EXPECT_NEAR(e[std::size_t(h + 1) * (degree + 1) + l], expected, 1e-12)
          << "Y " << harmonics[h].l << " " << harmonics[h].m << ", degree " << l;
    }
}

// exp(2 (direction . u)) is smooth (its degrees fall off fast, so 64 samples alias little) and
// its energies cannot depend on u: each degree's span is rotation invariant.
TEST(SphericalHarmonicEnergies, DoNotChangeWhenTheFunctionIsRotated) {
  constexpr int n = 64, degree = 16;
  const double axes[][3] = {{0, 0, 1}, {1, 0, 0}, {0.48, -0.6, 0.64}, {-0.36, 0.8, 0.48}};
  SphericalHarmonicEnergies transform(int(std::size(axes)), n, degree);
  std::span<double> samples = transform.samples();
  for (std::size_t a = 0; a < std::size(axes); ++a)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double theta = colatitude(j, n), phi = 2 * pi * k / n;
        const double x = std::sin(theta) * std::cos(phi), y = std::sin(theta) * std::sin(phi);
        const double along = x * axes[a][0] + y * axes[a][1] + std::cos(theta) * axes[a][2];
        samples[(a * n + j) * n + k] = std::exp(2 * along);
      }
  const std::vector<double> e = transform.energies();
  double total = 0;
  for (int l = 0; l <= degree; ++l) total += e[l] * e[l];
  // The whole energy: the integral of exp(4 x) over the sphere, 2 pi (e^4 - e^-4) / 4.
  EXPECT_NEAR(total, pi / 2 * (std::exp(4.0) - std::exp(-4.0)), 1e-9);
  for (std::size_t a = 1; a < std::size(axes); ++a)
    for (int l = 0; l <= degree; ++l)
      EXPECT_NEAR(e[a * (degree + 1) + l], e[l], 1e-9 * e[0]) << "axis " << a << ", degree " << l;
}

}  // namespace
}  // namespace reebdex
