// The `shd` baseline's distance (reebdex eval): Euclidean between two spherical harmonic
// descriptors (core/signatures/spherical_harmonic_descriptor.h), as Kazhdan et al. compare them;
// 0..2 for the unit-length descriptors. Up to the sampling, it bounds from below the L2 distance
// over the ball between the two voxel functions (each scaled to unit norm), whichever rotation of
// one.
#pragma once

#include <limits>
#include <span>

namespace reebdex {

// When either descriptor is missing (empty) or they were made with other options (lengths
// differ): the one value every reader of this distance tests for.
constexpr double kNoSphericalHarmonicDistance = std::numeric_limits<double>::max();

double spherical_harmonic_distance(std::span<const float> a, std::span<const float> b);

}  // namespace reebdex
