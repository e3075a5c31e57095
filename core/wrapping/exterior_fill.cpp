#include "core/wrapping/exterior_fill.h"

namespace reebdex {

std::vector<char> exterior_voxels(const VoxelBox& box, const std::vector<char>& blocked) {
  std::vector<char> outside(box.size(), 0);
  std::vector<std::size_t> queue;
  const std::size_t sx = std::size_t(box.ny) * box.nz, sy = box.nz;
  auto visit = [&](std::size_t v) {
    if (outside[v] || blocked[v]) return;
    outside[v] = 1;
    queue.push_back(v);
  };
  for (int i = 0; i < box.nx; ++i)
    for (int j = 0; j < box.ny; ++j)
      for (int k = 0; k < box.nz; ++k)
        if (i == 0 || j == 0 || k == 0 || i == box.nx - 1 || j == box.ny - 1 || k == box.nz - 1)
          visit(i * sx + j * sy + k);
  // Breadth first; the queue is a vector read from the front, every voxel enters it once.
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t v = queue[head];
    const int i = int(v / sx), j = int(v / sy % box.ny), k = int(v % box.nz);
    if (i > 0) visit(v - sx);
    if (i + 1 < box.nx) visit(v + sx);
    if (j > 0) visit(v - sy);
    if (j + 1 < box.ny) visit(v + sy);
    if (k > 0) visit(v - 1);
    if (k + 1 < box.nz) visit(v + 1);
  }
  return outside;
}

}  // namespace reebdex
