// The voxels of a box that are reachable from its border without crossing a blocked voxel: the
// outside of a wrapped shape. Whatever is enclosed (the cavity inside a closed part, the space
// between nested shells) is not reached, so the wrap keeps only its outer surface.
#pragma once

#include <cstddef>
#include <vector>

namespace reebdex {

// A box of nx * ny * nz voxels, voxel (i, j, k) at index (i * ny + j) * nz + k (z fastest, as in
// OpenVDB's dense grids).
struct VoxelBox {
  int nx = 0, ny = 0, nz = 0;
  std::size_t size() const { return std::size_t(nx) * std::size_t(ny) * std::size_t(nz); }
};

// 1 for the voxels connected to the box's border through unblocked voxels (face neighbours),
// 0 for the others (blocked or enclosed).
std::vector<char> exterior_voxels(const VoxelBox& box, const std::vector<char>& blocked);

}  // namespace reebdex
