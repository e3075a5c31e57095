#include "support/mesh_transforms.h"

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "support/shape_geometry.h"

namespace reebdex::shapes {

TriangleMesh transformed(const TriangleMesh& mesh, const std::array<double, 9>& rotation,
                         Vec3 translation, double scale) {
  TriangleMesh out = mesh;
  const auto& m = rotation;
  for (Vec3& p : out.positions) {
    const Vec3 q{m[0] * p.x + m[1] * p.y + m[2] * p.z, m[3] * p.x + m[4] * p.y + m[5] * p.z,
                 m[6] * p.x + m[7] * p.y + m[8] * p.z};
    p = q * scale + translation;
  }
  return out;
}

std::array<double, 9> rotation_matrix(Vec3 axis, double angle) {
  const Vec3 k = normalized(axis);
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  return {t * k.x * k.x + c,       t * k.x * k.y - s * k.z, t * k.x * k.z + s * k.y,
          t * k.x * k.y + s * k.z, t * k.y * k.y + c,       t * k.y * k.z - s * k.x,
          t * k.x * k.z - s * k.y, t * k.y * k.z + s * k.x, t * k.z * k.z + c};
}

namespace {

// Fisher-Yates with raw mt19937 output (std::shuffle and the distributions are not specified
// bit-exactly across standard libraries; mt19937 is).
std::vector<int> permutation(int count, std::mt19937& rng) {
  std::vector<int> p(count);
  for (int i = 0; i < count; ++i) p[i] = i;
  for (int i = count - 1; i > 0; --i) std::swap(p[i], p[rng() % static_cast<unsigned>(i + 1)]);
  return p;
}

}  // namespace

std::vector<int> renumbering_permutation(int vertex_count, unsigned seed) {
  std::mt19937 rng(seed);
  return permutation(vertex_count, rng);
}

TriangleMesh renumbered(const TriangleMesh& mesh, unsigned seed) {
  std::mt19937 rng(seed);
  const std::vector<int> vperm = permutation(mesh.vertex_count(), rng);
  const std::vector<int> fperm = permutation(mesh.triangle_count(), rng);
  TriangleMesh out;
  out.positions.resize(mesh.positions.size());
  for (int i = 0; i < mesh.vertex_count(); ++i) out.positions[vperm[i]] = mesh.positions[i];
  out.triangles.resize(mesh.triangles.size());
  for (int f = 0; f < mesh.triangle_count(); ++f) {
    const Triangle& t = mesh.triangles[f];
    const int r = static_cast<int>(rng() % 3u);
    out.triangles[fperm[f]] = {vperm[t[r]], vperm[t[(r + 1) % 3]], vperm[t[(r + 2) % 3]]};
  }
  return out;
}

}  // namespace reebdex::shapes
