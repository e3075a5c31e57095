#include "core/matching/spectral_distance.h"

#include <algorithm>
#include <cmath>

#include "core/matching/rigid_distance.h"

namespace reebdex {

std::vector<float> log_spectrum(const std::vector<double>& eigenvalues) {
  std::vector<float> out;
  out.reserve(eigenvalues.size());
  // Eigenvalues are positive; the floor only keeps a rounding error's zero finite.
  for (double e : eigenvalues) out.push_back(float(std::log(std::max(e, 1e-30))));
  return out;
}

double spectral_distance(std::span<const float> a, std::span<const float> b, SpectralForm form) {
  if (a.empty() || b.empty()) return kNoSpectralDistance;
  const std::size_t n = std::min(a.size(), b.size());
  double sum = 0;
  switch (form) {
    case SpectralForm::log_l2:
      for (std::size_t i = 0; i < n; ++i) {
        const double d = double(a[i]) - b[i];
        sum += d * d;
      }
      return std::sqrt(sum);
    case SpectralForm::log_l1:
      for (std::size_t i = 0; i < n; ++i) sum += std::abs(double(a[i]) - b[i]);
      return sum;
    case SpectralForm::weyl_l2:
      for (std::size_t i = 0; i < n; ++i) {
        // The eigenvalues themselves come back from their logarithms: a float's 24 bits keep
        // them to a relative 1e-6, far below the differences between shapes.
        const double d = (std::exp(double(a[i])) - std::exp(double(b[i]))) / double(i + 1);
        sum += d * d;
      }
      return std::sqrt(sum);
  }
  return sum;
}

double fused_distance(double rcu, double spectral, double spectral_weight) {
  if (spectral_weight <= 0) return rcu;
  if (spectral_weight >= 1) return spectral;
  return std::pow(rcu, 1 - spectral_weight) * std::pow(spectral, spectral_weight);
}

double fused_distance(double rcu, double spectral, double rigid, double spectral_weight,
                      double rigid_weight) {
  const double intrinsic =
      spectral == kNoSpectralDistance ? rcu : fused_distance(rcu, spectral, spectral_weight);
  if (rigid == kNoRigidDistance || rigid_weight <= 0) return intrinsic;
  if (rigid_weight >= 1) return rigid;
  return std::pow(intrinsic, 1 - rigid_weight) * std::pow(rigid, rigid_weight);
}

}  // namespace reebdex
