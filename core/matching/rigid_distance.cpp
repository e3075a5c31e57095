#include "core/matching/rigid_distance.h"

#include "core/signatures/panoramic_views.h"

namespace reebdex {

double rigid_distance(std::span<const float> a, std::span<const float> b) {
  if (a.empty() || b.empty() || a.size() != b.size()) return kNoRigidDistance;
  return panoramic_distance(a, b);
}

}  // namespace reebdex
