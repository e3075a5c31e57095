// The exterior flood fill: what is enclosed by blocked voxels is not outside.
#include <gtest/gtest.h>

#include "core/wrapping/exterior_fill.h"

namespace reebdex {
namespace {

std::size_t at(const VoxelBox& b, int i, int j, int k) {
  return (std::size_t(i) * b.ny + j) * b.nz + k;
}

TEST(ExteriorFill, HollowCubeEnclosesItsInside) {
  const VoxelBox box{9, 9, 9};
  std::vector<char> blocked(box.size(), 0);
  for (int i = 2; i <= 6; ++i)
    for (int j = 2; j <= 6; ++j)
      for (int k = 2; k <= 6; ++k)
        blocked[at(box, i, j, k)] = i == 2 || i == 6 || j == 2 || j == 6 || k == 2 || k == 6;
  const std::vector<char> outside = exterior_voxels(box, blocked);
  EXPECT_EQ(outside[at(box, 0, 0, 0)], 1);
  EXPECT_EQ(outside[at(box, 1, 4, 4)], 1);
  EXPECT_EQ(outside[at(box, 2, 4, 4)], 0);  // the wall
  EXPECT_EQ(outside[at(box, 4, 4, 4)], 0);  // the cavity
  EXPECT_EQ(outside[at(box, 3, 3, 3)], 0);
  // A hole of one voxel in the wall lets the outside in.
  blocked[at(box, 2, 4, 4)] = 0;
  const std::vector<char> opened = exterior_voxels(box, blocked);
  EXPECT_EQ(opened[at(box, 4, 4, 4)], 1);
  EXPECT_EQ(opened[at(box, 3, 3, 3)], 1);
}

}  // namespace
}  // namespace reebdex
