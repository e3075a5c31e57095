#include "support/voxel_solid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace reebdex::shapes {

namespace {

// Boundary of a voxelised solid {sdf < 0}, repaired so that it is one closed 2-manifold surface:
// one face-connected solid without cavities, and around every grid vertex the filled and the empty
// voxels of its 2x2x2 neighbourhood are each face-connected (which rules out voxels meeting only
// along an edge or at a corner). Quads are split into two triangles, outward oriented.
class VoxelSolid {
 public:
  VoxelSolid(const Sdf& sdf, Vec3 lo, Vec3 hi, double h) : h_(h) {
    const Vec3 size = hi - lo;
    for (int a = 0; a < 3; ++a)
      n_[a] = static_cast<int>(std::ceil((a == 0   ? size.x
                                          : a == 1 ? size.y
                                                   : size.z) /
                                         h)) +
              2 * kPad;
    const Vec3 centre = lerp(lo, hi, 0.5);
    origin_ = centre - Vec3{n_[0] * h, n_[1] * h, n_[2] * h} * 0.5;
    filled_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], 0);
    for (int k = kPad; k < n_[2] - kPad; ++k)
      for (int j = kPad; j < n_[1] - kPad; ++j)
        for (int i = kPad; i < n_[0] - kPad; ++i)
          filled_[cell(i, j, k)] = sdf(cell_centre(i, j, k)) < 0 ? 1 : 0;
    repair();
    // The outermost layer must have stayed empty (boundary() relies on it).
    for (int k = 0; k < n_[2]; ++k)
      for (int j = 0; j < n_[1]; ++j)
        for (int i = 0; i < n_[0]; ++i)
          if (filled_[cell(i, j, k)] &&
              (i == 0 || j == 0 || k == 0 || i == n_[0] - 1 || j == n_[1] - 1 || k == n_[2] - 1))
            throw std::runtime_error("VoxelSolid: repair reached the grid border");
  }

  TriangleMesh boundary() const {
    TriangleMesh mesh;
    const std::size_t corners = static_cast<std::size_t>(n_[0] + 1) * (n_[1] + 1) * (n_[2] + 1);
    std::vector<int> corner_vertex(corners, -1);
    auto corner = [&](int i, int j, int k) {
      const std::size_t c = (static_cast<std::size_t>(k) * (n_[1] + 1) + j) * (n_[0] + 1) + i;
      if (corner_vertex[c] < 0) {
        corner_vertex[c] = mesh.vertex_count();
        mesh.positions.push_back(origin_ + Vec3{i * h_, j * h_, k * h_});
      }
      return corner_vertex[c];
    };
    for (int k = 1; k < n_[2] - 1; ++k)
      for (int j = 1; j < n_[1] - 1; ++j)
        for (int i = 1; i < n_[0] - 1; ++i) {
          if (!filled_[cell(i, j, k)]) continue;
          const int c[3] = {i, j, k};
          for (int axis = 0; axis < 3; ++axis)
            for (int side : {-1, 1}) {
              int nb[3] = {i, j, k};
              nb[axis] += side;
              if (filled_[cell(nb[0], nb[1], nb[2])]) continue;
              const int u = (axis + 1) % 3, v = (axis + 2) % 3;
              // Counter-clockwise around +axis in (u, v); reversed for the -axis side.
              static constexpr int kOffsets[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
              int q[4];
              for (int m = 0; m < 4; ++m) {
                const int* o = kOffsets[side > 0 ? m : (4 - m) % 4];
                int p[3] = {c[0], c[1], c[2]};
                if (side > 0) p[axis] += 1;
                p[u] += o[0];
                p[v] += o[1];
                q[m] = corner(p[0], p[1], p[2]);
              }
              mesh.triangles.push_back({q[0], q[1], q[2]});
              mesh.triangles.push_back({q[0], q[2], q[3]});
            }
        }
    return mesh;
  }

 private:
  static constexpr int kPad = 3;  // empty layers around the solid's bounding box

  std::size_t cell(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i;
  }
  Vec3 cell_centre(int i, int j, int k) const {
    return origin_ + Vec3{(i + 0.5) * h_, (j + 0.5) * h_, (k + 0.5) * h_};
  }

  // Face-connected components of the cells with filled_ == value, starting from `seeds`; returns
  // the component label of each cell (-1 for the other value).
  std::vector<int> components(std::uint8_t value, int& count) const {
    std::vector<int> label(filled_.size(), -1);
    std::vector<std::size_t> stack;
    count = 0;
    const std::size_t sx = 1, sy = n_[0], sz = static_cast<std::size_t>(n_[0]) * n_[1];
    for (std::size_t start = 0; start < filled_.size(); ++start) {
      if (filled_[start] != value || label[start] >= 0) continue;
      label[start] = count;
      stack.push_back(start);
      while (!stack.empty()) {
        const std::size_t c = stack.back();
        stack.pop_back();
        const int i = static_cast<int>(c % n_[0]);
        const int j = static_cast<int>((c / n_[0]) % n_[1]);
        const int k = static_cast<int>(c / sz);
        const std::pair<bool, std::size_t> next[6] = {{i > 0, c - sx}, {i + 1 < n_[0], c + sx},
                                                      {j > 0, c - sy}, {j + 1 < n_[1], c + sy},
                                                      {k > 0, c - sz}, {k + 1 < n_[2], c + sz}};
        for (auto [inside, d] : next)
          if (inside && filled_[d] == value && label[d] < 0) {
            label[d] = count;
            stack.push_back(d);
          }
      }
      ++count;
    }
    return label;
  }

  // good[mask]: the 2x2x2 configuration (bit dx + 2 dy + 4 dz set = filled) has face-connected
  // filled and face-connected empty cells.
  static const std::array<bool, 256>& good_configurations() {
    static const std::array<bool, 256> table = [] {
      std::array<bool, 256> t{};
      auto connected = [](unsigned set) {
        if (set == 0) return true;
        unsigned seen = set & (~set + 1), frontier = seen;
        while (frontier) {
          unsigned next = 0;
          for (int b = 0; b < 8; ++b)
            if (frontier & (1u << b))
              for (int flip : {1, 2, 4}) next |= (1u << (b ^ flip));
          next &= set & ~seen;
          seen |= next;
          frontier = next;
        }
        return seen == set;
      };
      for (unsigned m = 0; m < 256; ++m) t[m] = connected(m) && connected(~m & 0xffu);
      return t;
    }();
    return table;
  }

  void repair() {
    const auto& good = good_configurations();
    for (int round = 0; round < 1000; ++round) {
      // Keep the largest solid component.
      int count = 0;
      std::vector<int> label = components(1, count);
      if (count > 1) {
        std::vector<std::size_t> size(count, 0);
        for (int l : label)
          if (l >= 0) ++size[l];
        const int keep =
            static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
        for (std::size_t c = 0; c < filled_.size(); ++c)
          if (label[c] >= 0 && label[c] != keep) filled_[c] = 0;
      }
      // Fill cavities: empty cells not connected to the (always empty) grid corner.
      label = components(0, count);
      if (count > 1)
        for (std::size_t c = 0; c < filled_.size(); ++c)
          if (label[c] > 0) filled_[c] = 1;  // cell 0, a grid corner, is outside
      // Fill every 2x2x2 block around a non-manifold grid vertex.
      bool changed = false;
      for (int k = 1; k < n_[2]; ++k)
        for (int j = 1; j < n_[1]; ++j)
          for (int i = 1; i < n_[0]; ++i) {
            unsigned mask = 0;
            for (int b = 0; b < 8; ++b)
              if (filled_[cell(i - 1 + (b & 1), j - 1 + ((b >> 1) & 1), k - 1 + ((b >> 2) & 1))])
                mask |= 1u << b;
            if (good[mask]) continue;
            for (int b = 0; b < 8; ++b)
              filled_[cell(i - 1 + (b & 1), j - 1 + ((b >> 1) & 1), k - 1 + ((b >> 2) & 1))] = 1;
            changed = true;
          }
      if (!changed) return;
    }
    throw std::runtime_error("VoxelSolid: manifold repair did not converge");
  }

  double h_;
  int n_[3];
  Vec3 origin_;
  std::vector<std::uint8_t> filled_;
};

}  // namespace

TriangleMesh voxel_boundary(const Sdf& sdf, Vec3 lo, Vec3 hi, double h) {
  return VoxelSolid(sdf, lo, hi, h).boundary();
}

}  // namespace reebdex::shapes
