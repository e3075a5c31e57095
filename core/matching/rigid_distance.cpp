#include "core/matching/rigid_distance.h"

#include "core/signatures/panoramic_views.h"

namespace reebdex {

double rigid_distance(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.empty() || b.empty() || a.size() != b.size()) return kNoRigidDistance;
  return panoramic_distance(a, b);
}

}  // namespace reebdex
