#include "core/signatures/surface_voxel_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace reebdex {
namespace {

// Voxels [low, high] along each axis (x, y, z): the marked ones and those within reach.
struct VoxelBox {
  int low[3], high[3];
};

// One axis of the separable transform over the box: d[q] = min over |t| <= reach of
// d[q + t] + t^2 along that axis. The loops run along x, contiguous in memory, whatever the
// axis, so that they vectorise.
void min_plus_pass(std::vector<float>& d, int size, const VoxelBox& box, int axis, int reach,
                   float cap) {
  std::vector<float> out(d.size(), cap);
  const std::ptrdiff_t strides[] = {1, size, std::ptrdiff_t(size) * size};
  const int x0 = box.low[0], x1 = box.high[0] + 1;
  for (int k = box.low[2]; k <= box.high[2]; ++k)
    for (int j = box.low[1]; j <= box.high[1]; ++j) {
      const std::size_t row = (std::size_t(k) * size + j) * size;
      const int q = axis == 0 ? 0 : axis == 1 ? j : k;  // the row's coordinate along the axis
      float* o = &out[row];
      for (int t = -reach; t <= reach; ++t) {
        const float add = float(t) * t;
        if (axis == 0) {
          const float* in = &d[row];
          for (int i = std::max(x0, -t); i < std::min(x1, size - t); ++i)
            o[i] = std::min(o[i], in[i + t] + add);
        } else {
          if (q + t < 0 || q + t >= size) continue;
          const float* in = &d[row + t * strides[axis]];
          for (int i = x0; i < x1; ++i) o[i] = std::min(o[i], in[i] + add);
        }
      }
    }
  d.swap(out);
}

// Marks the voxels within half a voxel (in each coordinate) of sample points of the surface.
class SurfaceRasteriser {
 public:
  explicit SurfaceRasteriser(int size)
      : size_(size), high_(size - 0.5), marked_(std::size_t(size) * size * size, 0) {}

  void add(Vec3 a, Vec3 b, Vec3 c) {
    const Vec3 low{std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), std::min({a.z, b.z, c.z})};
    const Vec3 high{std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y}),
                    std::max({a.z, b.z, c.z})};
    if (!(high.x >= -0.5 && high.y >= -0.5 && high.z >= -0.5 && low.x < high_ && low.y < high_ &&
          low.z < high_))
      return;  // outside the cube (also NaN)
    if (low.x >= -0.5 && low.y >= -0.5 && low.z >= -0.5 && high.x < high_ && high.y < high_ &&
        high.z < high_)
      return sample(a, b, c);
    // Partly outside: only the part inside is sampled, so that a triangle reaching far away
    // costs no more than one across the cube.
    const std::vector<Vec3> inside = clipped({a, b, c});
    for (std::size_t i = 2; i < inside.size(); ++i) sample(inside[0], inside[i - 1], inside[i]);
  }

  std::vector<char> take() { return std::move(marked_); }

 private:
  // Points of a regular subdivision of the triangle, at most half a voxel apart. The triangle is
  // inside the cube: no point needs a bounds check (the time goes into these loops on files of
  // large surface).
  void sample(Vec3 a, Vec3 b, Vec3 c) {
    const double edge = std::max({norm(b - a), norm(c - b), norm(a - c)});
    const int n = int(std::ceil(edge * 2));
    if (n <= 1) {
      mark_inside(a), mark_inside(b), mark_inside(c), mark_inside((a + b + c) * (1.0 / 3));
      return;
    }
    const Vec3 u = (b - a) * (1.0 / n), v = (c - a) * (1.0 / n);
    for (int i = 0; i <= n; ++i) {
      Vec3 p = a + u * i;
      for (int j = 0; i + j <= n; ++j, p = p + v) mark_inside(p);
    }
  }

  void mark_inside(Vec3 p) {
    // Rounded (p + 0.5 >= 0); the clamp keeps a rounding error on the cube's far face inside.
    const int i = std::min(size_ - 1, int(p.x + 0.5));
    const int j = std::min(size_ - 1, int(p.y + 0.5));
    const int k = std::min(size_ - 1, int(p.z + 0.5));
    marked_[(std::size_t(std::max(0, k)) * size_ + std::max(0, j)) * size_ + std::max(0, i)] = 1;
  }

  // The polygon clipped to the cube [-0.5, size - 0.5]^3 (Sutherland and Hodgman, 1974).
  std::vector<Vec3> clipped(std::vector<Vec3> polygon) const {
    for (int axis = 0; axis < 3; ++axis)
      for (const double side : {-1.0, 1.0}) {
        const double bound = side < 0 ? -0.5 : high_;
        auto over = [&](Vec3 p) {  // how far p is outside this face (negative: inside)
          const double x = axis == 0 ? p.x : axis == 1 ? p.y : p.z;
          return side * (x - bound);
        };
        std::vector<Vec3> kept;
        for (std::size_t i = 0; i < polygon.size(); ++i) {
          const Vec3 p = polygon[i], q = polygon[(i + 1) % polygon.size()];
          const double dp = over(p), dq = over(q);
          if (dp <= 0) kept.push_back(p);
          if ((dp <= 0) != (dq <= 0)) kept.push_back(lerp(p, q, dp / (dp - dq)));
        }
        polygon.swap(kept);
        if (polygon.size() < 3) return {};
      }
    return polygon;
  }

  int size_;
  double high_;
  std::vector<char> marked_;
};

std::vector<char> rasterised_surface(const TriangleMesh& mesh, const VoxelPlacement& placement) {
  std::vector<Vec3> g;
  g.reserve(mesh.positions.size());
  const Vec3 centre = placement.centre();
  for (const Vec3& p : mesh.positions)
    g.push_back(centre + (p - placement.origin) * placement.voxels_per_unit);
  SurfaceRasteriser rasteriser(placement.size);
  for (const Triangle& t : mesh.triangles) rasteriser.add(g[t[0]], g[t[1]], g[t[2]]);
  return rasteriser.take();
}

}  // namespace

double VoxelField::sample(Vec3 g) const {
  const double top = size_ - 1;
  if (!(g.x >= 0 && g.y >= 0 && g.z >= 0 && g.x <= top && g.y <= top && g.z <= top)) return 0;
  const int i = std::min(size_ - 2, int(g.x)), j = std::min(size_ - 2, int(g.y)),
            k = std::min(size_ - 2, int(g.z));
  const double x = g.x - i, y = g.y - j, z = g.z - k;
  const std::uint8_t* code = &codes_[(std::size_t(k) * size_ + j) * size_ + i];
  const std::size_t dy = size_, dz = std::size_t(size_) * size_;
  const float* t = table_.data();
  const float v[] = {t[code[0]],  t[code[1]],      t[code[dy]],      t[code[dy + 1]],
                     t[code[dz]], t[code[dz + 1]], t[code[dz + dy]], t[code[dz + dy + 1]]};
  const double c00 = v[0] + x * (v[1] - v[0]), c10 = v[2] + x * (v[3] - v[2]);
  const double c01 = v[4] + x * (v[5] - v[4]), c11 = v[6] + x * (v[7] - v[6]);
  const double c0 = c00 + y * (c10 - c00), c1 = c01 + y * (c11 - c01);
  return c0 + z * (c1 - c0);
}

std::vector<float> squared_distance_transform(const std::vector<char>& marked, int size,
                                              float cap) {
  std::vector<float> d(marked.size(), cap);
  VoxelBox box{{size, size, size}, {-1, -1, -1}};
  for (int k = 0; k < size; ++k)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        const std::size_t v = (std::size_t(k) * size + j) * size + i;
        if (!marked[v]) continue;
        d[v] = 0;
        const int at[] = {i, j, k};
        for (int a = 0; a < 3; ++a)
          box.low[a] = std::min(box.low[a], at[a]), box.high[a] = std::max(box.high[a], at[a]);
      }
  if (box.high[0] < 0) return d;  // nothing marked
  // A marked voxel within sqrt(cap) is within that many voxels along each axis: farther voxels
  // (outside the marks' box grown by that) keep the cap.
  const int reach = std::min(size - 1, int(std::sqrt(double(cap))));
  for (int a = 0; a < 3; ++a)
    box.low[a] = std::max(0, box.low[a] - reach),
    box.high[a] = std::min(size - 1, box.high[a] + reach);
  for (int axis = 0; axis < 3; ++axis) min_plus_pass(d, size, box, axis, reach, cap);
  return d;
}

VoxelField surface_voxel_field(const TriangleMesh& mesh, const VoxelPlacement& placement,
                               VoxelFunction function, double width) {
  const int size = placement.size;
  std::vector<char> marked = rasterised_surface(mesh, placement);
  std::vector<std::uint8_t> codes(marked.size());
  std::vector<float> table(256, 0.0f);
  if (function == VoxelFunction::surface) {
    for (std::size_t v = 0; v < marked.size(); ++v) codes[v] = std::uint8_t(marked[v]);
    table[1] = 1;
    return VoxelField(size, std::move(codes), std::move(table));
  }
  // Squared distances between voxel centres are whole numbers, each a code: the Gaussian's table
  // holds them up to where it is below 1e-6 (the square root of 14 widths), code `reach` is 0.
  const int reach = std::min(255, int(std::ceil(14 * width * width)));
  for (int d2 = 0; d2 < reach; ++d2) table[d2] = float(std::exp(-d2 / (width * width)));
  const std::vector<float> d2 = squared_distance_transform(marked, size, float(reach));
  for (std::size_t v = 0; v < d2.size(); ++v) codes[v] = std::uint8_t(d2[v]);
  return VoxelField(size, std::move(codes), std::move(table));
}

}  // namespace reebdex
