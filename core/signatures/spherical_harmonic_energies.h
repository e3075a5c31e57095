// The energy of each degree of the spherical harmonic expansion of functions sampled on spheres:
// ||f_l|| = sqrt(sum_{m=-l..l} |a_lm|^2), with a_lm = integral of f conj(Y_lm) over the unit
// sphere. These norms do not change when f is rotated (each degree's span is rotation invariant),
// which is what makes the spherical harmonic descriptor rotation invariant (Kazhdan, Funkhouser,
// Rusinkiewicz, "Rotation invariant spherical harmonic representation of 3D shape descriptors",
// SGP 2003).
//
// Samples: n x n per sphere, ring j at colatitude theta_j = pi (j + 1/2) / n, point k at
// longitude phi_k = 2 pi k / n. Along phi the transform is FFTW's real-to-complex DFT; along theta
// the orthonormal associated Legendre functions (a three-term recurrence) integrated with Fejer's
// first quadrature rule, exact for polynomials in cos(theta) of degree < n: for n >= 2 L + 2, a
// function of degree <= L (band-limited) gets its exact energies, up to rounding.
//
// libsharp (Debian's libsharp-dev) also does spherical harmonic transforms, but it is not among
// reebdex's dependencies and its grids and API serve transforms of degree in the thousands; this
// one is of degree 16 on 64 x 64 samples, a small sum after the FFT.
#pragma once

#include <complex>
#include <span>
#include <vector>

namespace reebdex {

// Fejer's first rule on [-1, 1] at x_j = cos(theta_j): sum_j w_j p(x_j) is the integral of p
// for every polynomial of degree < n. The weights sum to 2.
std::vector<double> fejer_weights(int n);

// The orthonormal associated Legendre functions at x = cos(theta), for 0 <= m <= l <= max_degree:
// Y_lm(theta, phi) = P_lm(cos theta) e^{i m phi} is orthonormal on the unit sphere (with the
// Condon-Shortley sign). Entry [l * (l + 1) / 2 + m]. |x| <= 1.
std::vector<double> normalised_legendre(int max_degree, double x);

// A transform for `spheres` spheres of n x n samples, up to degree max_degree (< n / 2). Owns its
// FFTW plan (made and destroyed under FFTW's thread-safe planner): make one per thread, or per
// call.
class SphericalHarmonicEnergies {
 public:
  SphericalHarmonicEnergies(int spheres, int n, int max_degree);
  ~SphericalHarmonicEnergies();
  SphericalHarmonicEnergies(const SphericalHarmonicEnergies&) = delete;
  SphericalHarmonicEnergies& operator=(const SphericalHarmonicEnergies&) = delete;

  // The samples to fill before energies(): sphere s, ring j, point k at [(s * n + j) * n + k].
  std::span<double> samples() { return samples_; }
  // ||f_l|| of each sphere: entry [s * (max_degree + 1) + l].
  std::vector<double> energies();

 private:
  int spheres_, n_, max_degree_;
  std::vector<double> samples_;
  std::vector<std::complex<double>> spectra_;  // per ring, n / 2 + 1 coefficients
  std::vector<double> weighted_legendre_;      // [j][l (l + 1) / 2 + m] times Fejer's weight
  void* plan_ = nullptr;                       // fftw_plan
};

}  // namespace reebdex
