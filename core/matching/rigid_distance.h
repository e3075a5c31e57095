// The rigid term of a model distance (docs/matching.md, Rigid term): how far apart two shapes'
// panoramic views are, for models that have them.
#pragma once

#include <limits>
#include <span>

namespace reebdex {

// rigid_distance() when either shape has no panoramic views (a model indexed before the rigid
// term, until it is reindexed): the one value every reader of a distance's rigid part tests for.
constexpr double kNoRigidDistance = std::numeric_limits<double>::max();

// panoramic_distance of the two descriptors; kNoRigidDistance when either is empty or they were
// made with other options (their sizes differ).
double rigid_distance(std::span<const float> a, std::span<const float> b);

}  // namespace reebdex
