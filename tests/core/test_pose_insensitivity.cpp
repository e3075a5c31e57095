// Pose: a limb straight and bent by 90 degrees has nearly the same tip-chart signatures, much
// closer to each other than to those of a limb of another shape (a tapered one).
#include <gtest/gtest.h>

#include <algorithm>

#include "core/shape_signature.h"
#include "support/shapes.h"
#include "support/signature_matching.h"

namespace reebdex {
namespace {

// The two tip charts of a capsule: its two largest disks. (The third chart, around the maximum
// of f where the fronts from the tips meet, moves with the pose by construction of f and is
// left out: a limb on a body ends at the body, not at a maximum.)
std::vector<ReebChart> tip_charts(const ShapeSignature& s) {
  std::vector<ReebChart> disks;
  for (const ReebChart& c : s.charts)
    if (c.type == ChartType::disk) disks.push_back(c);
  std::sort(disks.begin(), disks.end(),
            [](const ReebChart& a, const ReebChart& b) { return a.area_ratio > b.area_ratio; });
  disks.resize(std::min<std::size_t>(disks.size(), 2));
  return disks;
}

// Sum over the best pairing of the tip charts, as the model distance will be.
double disk_distance(const ShapeSignature& a, const ShapeSignature& b) {
  const std::vector<ReebChart> da = tip_charts(a), db = tip_charts(b);
  const auto pairing = testing::pair_charts(da, db);
  double sum = 0;
  for (double d : pairing.distances) sum += d;
  return sum;
}

TEST(PoseInsensitivity, BentLimbIsCloserToStraightThanAnotherShapeIs) {
  auto straight = compute_shape_signature(shapes::limb(0, 48), 0);
  auto bent = compute_shape_signature(shapes::limb(90, 48), 0);
  auto tapered = compute_shape_signature(shapes::tapered_limb(48), 0);
  ASSERT_TRUE(straight.ok() && bent.ok() && tapered.ok());
  const double same_shape = disk_distance(*straight, *bent);
  const double other_shape =
      std::min(disk_distance(*straight, *tapered), disk_distance(*bent, *tapered));
  std::printf("straight vs bent %.4f, vs tapered %.4f\n", same_shape, other_shape);
  // The margin asserted: the bent limb is at least 3 times closer than the other shape
  // (measured: 4.3 times).
  EXPECT_LT(3 * same_shape, other_shape);
}

}  // namespace
}  // namespace reebdex
