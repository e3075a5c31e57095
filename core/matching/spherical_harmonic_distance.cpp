#include "core/matching/spherical_harmonic_distance.h"

#include <Eigen/Core>
#include <cmath>

namespace reebdex {

double spherical_harmonic_distance(std::span<const float> a, std::span<const float> b) {
  if (a.empty() || a.size() != b.size()) return kNoSphericalHarmonicDistance;
  // Eigen's packets: a ranking sums hundreds of values per model, and a plain float loop is not
  // vectorised (reordering its sum would change its rounding).
  const Eigen::Map<const Eigen::VectorXf> x(a.data(), Eigen::Index(a.size()));
  const Eigen::Map<const Eigen::VectorXf> y(b.data(), Eigen::Index(b.size()));
  return std::sqrt(double((x - y).squaredNorm()));
}

}  // namespace reebdex
