#include "support/smooth_solid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "support/shape_geometry.h"

namespace reebdex::shapes {

namespace {

// Vertex neighbours (one entry per undirected edge end), CSR.
struct Neighbours {
  std::vector<int> offsets;
  std::vector<int> list;
};

Neighbours vertex_neighbours(const TriangleMesh& mesh) {
  const std::vector<std::uint64_t> edges = unique_edge_keys(mesh);
  Neighbours n;
  n.offsets.assign(mesh.positions.size() + 1, 0);
  for (std::uint64_t e : edges) {
    ++n.offsets[(e >> 32) + 1];
    ++n.offsets[(e & 0xffffffffu) + 1];
  }
  for (std::size_t i = 1; i < n.offsets.size(); ++i) n.offsets[i] += n.offsets[i - 1];
  n.list.resize(edges.size() * 2);
  std::vector<int> fill(n.offsets.begin(), n.offsets.end() - 1);
  for (std::uint64_t e : edges) {
    const int a = static_cast<int>(e >> 32), b = static_cast<int>(e & 0xffffffffu);
    n.list[fill[a]++] = b;
    n.list[fill[b]++] = a;
  }
  return n;
}

// Taubin's lambda/mu smoothing with the umbrella Laplacian: a low-pass filter that removes the
// voxel staircase without the shrinking of plain Laplacian smoothing. Connectivity is unchanged.
void taubin_smooth(TriangleMesh& mesh, int iterations, double lambda = 0.5, double mu = -0.53) {
  const Neighbours n = vertex_neighbours(mesh);
  std::vector<Vec3> next(mesh.positions.size());
  auto step = [&](double factor) {
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const int begin = n.offsets[v], end = n.offsets[v + 1];
      if (begin == end) {
        next[v] = mesh.positions[v];
        continue;
      }
      Vec3 mean;
      for (int i = begin; i < end; ++i) mean = mean + mesh.positions[n.list[i]];
      mean = mean * (1.0 / (end - begin));
      next[v] = mesh.positions[v] + (mean - mesh.positions[v]) * factor;
    }
    mesh.positions.swap(next);
  };
  for (int it = 0; it < iterations; ++it) {
    step(lambda);
    step(mu);
  }
}

// Moves p onto the zero set of sdf by a few Newton steps along the (numerical) gradient.
Vec3 project_to_zero_set(const Sdf& sdf, Vec3 p, double h) {
  const double e = 1e-3 * h;
  for (int it = 0; it < 4; ++it) {
    const double f = sdf(p);
    const Vec3 g{(sdf(p + Vec3{e, 0, 0}) - sdf(p - Vec3{e, 0, 0})) / (2 * e),
                 (sdf(p + Vec3{0, e, 0}) - sdf(p - Vec3{0, e, 0})) / (2 * e),
                 (sdf(p + Vec3{0, 0, e}) - sdf(p - Vec3{0, 0, e})) / (2 * e)};
    const double g2 = dot(g, g);
    if (!(g2 > 1e-12)) break;
    Vec3 step = g * (f / g2);
    const double len = norm(step);
    if (len > 0.5 * h) step = step * (0.5 * h / len);  // never jump far in one step
    p = p - step;
    if (std::abs(f) < 1e-9 * h) break;
  }
  return p;
}

}  // namespace

TriangleMesh smooth_solid(const Sdf& sdf, Vec3 lo, Vec3 hi, double h) {
  TriangleMesh mesh = voxel_boundary(sdf, lo, hi, h);
  taubin_smooth(mesh, 20);
  const Neighbours n = vertex_neighbours(mesh);
  std::vector<Vec3> next(mesh.positions.size());
  for (int round = 0; round < 12; ++round) {
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const int begin = n.offsets[v], end = n.offsets[v + 1];
      Vec3 mean;
      for (int i = begin; i < end; ++i) mean = mean + mesh.positions[n.list[i]];
      mean = mean * (1.0 / (end - begin));
      next[v] = project_to_zero_set(sdf, lerp(mesh.positions[v], mean, 0.5), h);
    }
    mesh.positions.swap(next);
  }
  return mesh;
}

}  // namespace reebdex::shapes
