// The spectral term of a model distance (docs/matching.md, Spectral term): the Euclidean distance
// between the logarithms of two Laplace-Beltrami spectra (laplace_spectrum.h), and its fusion
// with the chart distance.
#pragma once

#include <limits>
#include <span>
#include <vector>

#include "core/matching/distance_options.h"

namespace reebdex {

// spectral_distance() when either shape has no spectrum (a model analysed without one): the one
// value every reader of a distance's spectral part tests for.
constexpr double kNoSpectralDistance = std::numeric_limits<double>::max();

// log of each eigenvalue, as ranking keeps it (narrowed to float, computed once).
std::vector<float> log_spectrum(const std::vector<double>& eigenvalues);

// The distance of two log spectra in `form`, over the eigenvalues both have: by default
// sqrt(sum_i (log a_i - log b_i)^2), where the ratio of two eigenvalues is what counts, whatever
// their rank (on the development sets it ranks as well as or better than L1 of the logarithms or
// L2 of lambda_i / i: docs/choices.md, "Spectrum"). kNoSpectralDistance when either is empty.
double spectral_distance(std::span<const float> a, std::span<const float> b,
                         SpectralForm form = SpectralForm::log_l2);

// rcu^(1 - w) * spectral^w: a weighted geometric mean, which ranks the same whatever the scale of
// either distance, so it needs no normalising constant from the collection (docs/choices.md,
// "Fusion").
double fused_distance(double rcu, double spectral, double spectral_weight);
// With the rigid term: fused_distance(rcu, spectral, w)^(1 - r) * rigid^r, a weighted geometric
// mean of the three, r = rigid_weight. A term one side lacks (kNoSpectralDistance,
// kNoRigidDistance) is left out and the others keep their proportions.
double fused_distance(double rcu, double spectral, double rigid, double spectral_weight,
                      double rigid_weight);

}  // namespace reebdex
