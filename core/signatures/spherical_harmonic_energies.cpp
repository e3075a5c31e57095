#include "core/signatures/spherical_harmonic_energies.h"

#include <fftw3.h>

#include <cmath>
#include <new>
#include <numbers>

namespace reebdex {
namespace {

int triangle_index(int l, int m) {
  return l * (l + 1) / 2 + m;
}

}  // namespace

// Waldvogel, "Fast construction of the Fejer and Clenshaw-Curtis quadrature rules" (BIT 2006):
// w_j = (2 / n) (1 - 2 sum_{k=1}^{n/2} cos(2 k theta_j) / (4 k^2 - 1)).
std::vector<double> fejer_weights(int n) {
  std::vector<double> weights(n);
  for (int j = 0; j < n; ++j) {
    const double theta = std::numbers::pi * (j + 0.5) / n;
    double sum = 0;
    for (int k = 1; k <= n / 2; ++k) sum += std::cos(2 * k * theta) / (4.0 * k * k - 1);
    weights[j] = 2.0 / n * (1 - 2 * sum);
  }
  return weights;
}

// The standard stable recurrence on the orthonormal functions: P_00 = 1 / sqrt(4 pi),
// P_mm = -sqrt((2m + 1) / 2m) sin(theta) P_(m-1)(m-1), then in l at fixed m
// P_lm = a_lm (x P_(l-1)m - P_(l-2)m / a_(l-1)m), a_lm = sqrt((4 l^2 - 1) / (l^2 - m^2)).
std::vector<double> normalised_legendre(int max_degree, double x) {
  std::vector<double> p(std::size_t((max_degree + 1) * (max_degree + 2) / 2));
  const double s = std::sqrt(std::max(0.0, 1 - x * x));
  double diagonal = 1 / std::sqrt(4 * std::numbers::pi);
  for (int m = 0; m <= max_degree; ++m) {
    if (m > 0) diagonal *= -std::sqrt((2.0 * m + 1) / (2.0 * m)) * s;
    p[triangle_index(m, m)] = diagonal;
    double previous = 0, current = diagonal, previous_a = 0;
    for (int l = m + 1; l <= max_degree; ++l) {
      const double a = std::sqrt((4.0 * l * l - 1) / (double(l) * l - double(m) * m));
      const double next = a * (x * current - (previous_a > 0 ? previous / previous_a : 0));
      p[triangle_index(l, m)] = next;
      previous = current, current = next, previous_a = a;
    }
  }
  return p;
}

SphericalHarmonicEnergies::SphericalHarmonicEnergies(int spheres, int n, int max_degree)
    : spheres_(spheres),
      n_(n),
      max_degree_(max_degree),
      samples_(std::size_t(spheres) * n * n),
      spectra_(std::size_t(spheres) * n * (n / 2 + 1)) {
  const std::vector<double> weights = fejer_weights(n);
  const std::size_t per_ring = std::size_t((max_degree + 1) * (max_degree + 2) / 2);
  weighted_legendre_.reserve(per_ring * n);
  for (int j = 0; j < n; ++j) {
    const double x = std::cos(std::numbers::pi * (j + 0.5) / n);
    // The phi integral's 2 pi / n too: a_lm is then a plain sum over the samples' spectra.
    const double w = weights[j] * 2 * std::numbers::pi / n;
    for (double p : normalised_legendre(max_degree, x)) weighted_legendre_.push_back(w * p);
  }
  const int length[] = {n};
  auto* out = reinterpret_cast<fftw_complex*>(spectra_.data());
  // Analyses plan on several threads at once: the planner's own lock (fftw3_threads), which also
  // covers fftw_destroy_plan. Executing a plan is thread-safe.
  fftw_make_planner_thread_safe();
  // FFTW_ESTIMATE: planning looks at no data and takes microseconds, the same plan every time.
  plan_ = fftw_plan_many_dft_r2c(1, length, spheres * n, samples_.data(), nullptr, 1, n, out,
                                 nullptr, 1, n / 2 + 1, FFTW_ESTIMATE);
  if (plan_ == nullptr) throw std::bad_alloc();
}

SphericalHarmonicEnergies::~SphericalHarmonicEnergies() {
  fftw_destroy_plan(static_cast<fftw_plan>(plan_));
}

std::vector<double> SphericalHarmonicEnergies::energies() {
  fftw_execute(static_cast<fftw_plan>(plan_));
  const int degrees = max_degree_ + 1, per_ring = degrees * (degrees + 1) / 2;
  std::vector<double> out(std::size_t(spheres_) * degrees);
  std::vector<std::complex<double>> a(per_ring);
  for (int s = 0; s < spheres_; ++s) {
    std::fill(a.begin(), a.end(), std::complex<double>{});
    for (int j = 0; j < n_; ++j) {
      const std::complex<double>* f = &spectra_[(std::size_t(s) * n_ + j) * (n_ / 2 + 1)];
      const double* p = &weighted_legendre_[std::size_t(j) * per_ring];
      for (int l = 0; l <= max_degree_; ++l)
        for (int m = 0; m <= l; ++m) a[triangle_index(l, m)] += p[triangle_index(l, m)] * f[m];
    }
    // A real function has a_l(-m) = (-1)^m conj(a_lm): the negative orders count as the positive.
    for (int l = 0; l <= max_degree_; ++l) {
      double sum = std::norm(a[triangle_index(l, 0)]);
      for (int m = 1; m <= l; ++m) sum += 2 * std::norm(a[triangle_index(l, m)]);
      out[std::size_t(s) * degrees + l] = std::sqrt(sum);
    }
  }
  return out;
}

}  // namespace reebdex
