// A function of space made from a surface, on a cube of voxels: the surface's indicator (1 in the
// voxels it passes through), or the Gaussian of its Euclidean distance transform,
// exp(-(d / width)^2), which Kazhdan et al. found more robust (a surface moved by a fraction of a
// voxel changes it a little, not by a voxel's whole value). Made from the triangles as they are:
// soups, open surfaces and overlapping parts are rasterised like any other.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"

namespace reebdex {

enum class VoxelFunction { surface, gaussian_distance };

// Where the surface lies in the cube: voxel (i, j, k) has its centre at grid coordinates
// (i, j, k); a point p of the surface is at centre + (p - origin) * voxels_per_unit.
struct VoxelPlacement {
  int size = 64;  // voxels per side
  Vec3 origin;
  double voxels_per_unit = 1;
  Vec3 centre() const { return Vec3{1, 1, 1} * ((size - 1) / 2.0); }
};

// The function takes few values (1 or 0; a Gaussian of whole squared distances): each voxel holds
// a byte, the index of its value in a table, so that the cube (a quarter of its size in floats)
// stays in cache while the spheres sample it.
class VoxelField {
 public:
  VoxelField(int size, std::vector<std::uint8_t> codes, std::vector<float> table)
      : size_(size), codes_(std::move(codes)), table_(std::move(table)) {}
  int size() const { return size_; }
  float at(int i, int j, int k) const {
    return table_[codes_[(std::size_t(k) * size_ + j) * size_ + i]];
  }
  // Trilinear interpolation at grid coordinates; 0 outside the cube.
  double sample(Vec3 g) const;

 private:
  int size_;
  std::vector<std::uint8_t> codes_;  // size^3, x fastest
  std::vector<float> table_;         // 256 values
};

// The surface is sampled on each triangle at most half a voxel apart; parts outside the cube are
// clipped off first (so a triangle reaching far costs no more than one across the cube). width:
// of the Gaussian, in voxels, at most 4.
VoxelField surface_voxel_field(const TriangleMesh& mesh, const VoxelPlacement& placement,
                               VoxelFunction function, double width);

// The squared Euclidean distance, in voxels, from each voxel centre to the nearest marked one,
// capped at `cap`: voxels farther than sqrt(cap) from every marked one, or with none marked, get
// cap. Exact: separable in the axes, each a min-plus pass over the sqrt(cap) voxels either side
// (a Gaussian of a few voxels' width needs a few voxels' reach, where Felzenszwalb and
// Huttenlocher's exact envelope over whole lines measured slower). marked: size^3, x fastest.
std::vector<float> squared_distance_transform(const std::vector<char>& marked, int size, float cap);

}  // namespace reebdex
