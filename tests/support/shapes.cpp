#include "support/shapes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace reebdex::shapes {
namespace {

constexpr double kPi = std::numbers::pi;

Vec3 normalized(Vec3 v) {
  const double n = norm(v);
  return n > 0 ? v * (1.0 / n) : v;
}

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

// 1-to-4 split of every triangle at its edge midpoints (midpoints appended in order of first
// appearance, so the result is deterministic). `project` maps each new midpoint if given.
TriangleMesh midpoint_subdivide(const TriangleMesh& mesh,
                                const std::function<Vec3(Vec3)>& project = nullptr) {
  TriangleMesh out;
  out.positions = mesh.positions;
  out.triangles.reserve(mesh.triangles.size() * 4);
  std::unordered_map<std::uint64_t, int> midpoint;
  midpoint.reserve(mesh.triangles.size() * 2);
  auto mid = [&](int a, int b) {
    auto [it, inserted] = midpoint.try_emplace(edge_key(a, b), out.vertex_count());
    if (inserted) {
      Vec3 p = lerp(mesh.positions[a], mesh.positions[b], 0.5);
      out.positions.push_back(project ? project(p) : p);
    }
    return it->second;
  };
  for (const Triangle& t : mesh.triangles) {
    const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({ab, t[1], bc});
    out.triangles.push_back({ca, bc, t[2]});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

// Vertex neighbours (one entry per undirected edge end), CSR.
struct Neighbours {
  std::vector<int> offsets;
  std::vector<int> list;
};

Neighbours vertex_neighbours(const TriangleMesh& mesh) {
  std::vector<std::uint64_t> edges;
  edges.reserve(mesh.triangles.size() * 3);
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) edges.push_back(edge_key(t[k], t[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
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

// ---- concentric rings (disk, cone) -------------------------------------------------------------

// Triangulates the strip between two closed rings of vertex indices whose vertices sit at angles
// 2*pi*j/n, merging by angle; triangles are counter-clockwise seen from +z when `inner` is the ring
// of smaller radius and angles increase counter-clockwise.
void stitch_rings(const std::vector<int>& inner, const std::vector<int>& outer,
                  std::vector<Triangle>& out) {
  const int ni = static_cast<int>(inner.size()), no = static_cast<int>(outer.size());
  if (ni == 1) {
    for (int j = 0; j < no; ++j) out.push_back({inner[0], outer[j], outer[(j + 1) % no]});
    return;
  }
  int i = 0, j = 0;
  while (i < ni || j < no) {
    // Advance on the ring whose next vertex comes first in angle (cross-multiplied fractions).
    const bool advance_outer = i == ni || (j < no && static_cast<long long>(j + 1) * ni <=
                                                         static_cast<long long>(i + 1) * no);
    if (advance_outer) {
      out.push_back({inner[i % ni], outer[j], outer[(j + 1) % no]});
      ++j;
    } else {
      out.push_back({inner[i], outer[j % no], inner[(i + 1) % ni]});
      ++i;
    }
  }
}

// ---- voxel solids -------------------------------------------------------------------------------

using Sdf = std::function<double(Vec3)>;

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

// Smooth solid {sdf < 0} as a closed manifold mesh: the boundary of its voxels of size h
// (repaired to be a manifold, so the topology is exact), Taubin-smoothed to remove the staircase,
// then alternately relaxed (umbrella step, which evens out the triangles) and projected back onto
// the zero set of sdf. Only positions move; the connectivity is the voxel boundary's.
TriangleMesh smooth_solid(const Sdf& sdf, Vec3 lo, Vec3 hi, double h) {
  TriangleMesh mesh = VoxelSolid(sdf, lo, hi, h).boundary();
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

// Polynomial smooth minimum / maximum (blend width k).
double smooth_min(double a, double b, double k) {
  const double t = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - t * t * k * 0.25;
}
double smooth_max(double a, double b, double k) {
  return -smooth_min(-a, -b, k);
}

double length2(double x, double y) {
  return std::sqrt(x * x + y * y);
}

double capsule_sdf(Vec3 p, Vec3 a, Vec3 b, double r) {
  const Vec3 pa = p - a, ba = b - a;
  const double t = std::clamp(dot(pa, ba) / dot(ba, ba), 0.0, 1.0);
  return norm(pa - ba * t) - r;
}

// Signed distance (approximate outside the sphere case) to an axis-aligned ellipsoid.
double ellipsoid_sdf(Vec3 p, Vec3 r) {
  const Vec3 q{p.x / r.x, p.y / r.y, p.z / r.z};
  const Vec3 q2{p.x / (r.x * r.x), p.y / (r.y * r.y), p.z / (r.z * r.z)};
  const double k0 = norm(q), k1 = norm(q2);
  if (k1 == 0) return -std::min({r.x, r.y, r.z});
  return k0 * (k0 - 1.0) / k1;
}

}  // namespace

// ---- primitives --------------------------------------------------------------------------------

TriangleMesh icosphere(int subdivisions, double radius) {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh mesh;
  mesh.positions = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                    {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                    {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (Vec3& p : mesh.positions) p = normalized(p);
  for (int s = 0; s < subdivisions; ++s) mesh = midpoint_subdivide(mesh, normalized);
  for (Vec3& p : mesh.positions) p = p * radius;
  return mesh;
}

TriangleMesh uv_torus(int major_segments, int minor_segments, double major_radius,
                      double minor_radius) {
  TriangleMesh mesh;
  const int n = major_segments, m = minor_segments;
  mesh.positions.reserve(static_cast<std::size_t>(n) * m);
  for (int i = 0; i < n; ++i) {
    const double u = 2 * kPi * i / n;
    for (int j = 0; j < m; ++j) {
      const double v = 2 * kPi * j / m;
      const double rho = major_radius + minor_radius * std::cos(v);
      mesh.positions.push_back({rho * std::cos(u), rho * std::sin(u), minor_radius * std::sin(v)});
    }
  }
  auto id = [m, n](int i, int j) { return (i % n) * m + (j % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      // d/du x d/dv points outward, so (i,j) -> (i+1,j) -> (i+1,j+1) is counter-clockwise.
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

TriangleMesh flat_disk(int rings, int segments_per_ring_base, double radius) {
  TriangleMesh mesh;
  mesh.positions.push_back({0, 0, 0});
  std::vector<int> inner = {0};
  for (int k = 1; k <= rings; ++k) {
    const int count = k * segments_per_ring_base;
    const double r = radius * k / rings;
    std::vector<int> outer;
    for (int j = 0; j < count; ++j) {
      const double a = 2 * kPi * j / count;
      outer.push_back(mesh.vertex_count());
      mesh.positions.push_back({r * std::cos(a), r * std::sin(a), 0});
    }
    stitch_rings(inner, outer, mesh.triangles);
    inner = std::move(outer);
  }
  return mesh;
}

TriangleMesh cone(double radius, double height, int rings, int segments) {
  TriangleMesh mesh;
  mesh.positions.push_back({0, 0, height});
  std::vector<int> inner = {0};
  for (int k = 1; k <= rings; ++k) {
    const int count = std::max(3, static_cast<int>(std::lround(double(k) * segments / rings)));
    const double t = double(k) / rings;
    std::vector<int> outer;
    for (int j = 0; j < count; ++j) {
      const double a = 2 * kPi * j / count;
      outer.push_back(mesh.vertex_count());
      mesh.positions.push_back(
          {radius * t * std::cos(a), radius * t * std::sin(a), height * (1.0 - t)});
    }
    stitch_rings(inner, outer, mesh.triangles);
    inner = std::move(outer);
  }
  return mesh;
}

// ---- smooth solids ------------------------------------------------------------------------------

TriangleMesh genus_surface(int genus, int resolution) {
  if (genus < 0 || genus > 4) throw std::invalid_argument("genus_surface: genus must be 0..4");
  if (resolution < 4) throw std::invalid_argument("genus_surface: resolution must be >= 4");
  constexpr double kSpacing = 2.2, kHalfWidth = 1.2, kHalfThickness = 0.5, kHoleRadius = 0.5;
  constexpr double kEdgeRound = 0.3, kRimBlend = 0.3;
  // Stadium half segment: genus 0 and 1 use the slab of genus 2 (so that all have a few thousand
  // vertices), with no hole or one hole in the middle.
  const double a = 0.5 * kSpacing * std::max(genus - 1, 1);
  std::vector<double> holes;
  for (int i = 0; i < genus; ++i) holes.push_back((i - 0.5 * (genus - 1)) * kSpacing);
  const Sdf sdf = [=](Vec3 p) {
    // Rounded extrusion of a stadium (points within kHalfWidth of the segment [-a, a] x {0}).
    const double d2 = length2(std::max(std::abs(p.x) - a, 0.0), p.y) - kHalfWidth;
    const double wx = d2 + kEdgeRound, wy = std::abs(p.z) - kHalfThickness + kEdgeRound;
    double d = length2(std::max(wx, 0.0), std::max(wy, 0.0)) + std::min(std::max(wx, wy), 0.0) -
               kEdgeRound;
    for (double hx : holes) d = smooth_max(d, kHoleRadius - length2(p.x - hx, p.y), kRimBlend);
    return d;
  };
  const Vec3 hi{a + kHalfWidth, kHalfWidth, kHalfThickness};
  return smooth_solid(sdf, Vec3{} - hi, hi, 1.0 / resolution);
}

std::vector<Vec3> limb_directions(int limbs) {
  const double s3 = std::sqrt(3.0) / 2;
  switch (limbs) {
    case 0:
      return {};
    case 1:
      return {{1, 0, 0}};
    case 2:
      return {{1, 0, 0}, {-1, 0, 0}};
    case 3:
      return {{1, 0, 0}, {-0.5, s3, 0}, {-0.5, -s3, 0}};
    case 4: {
      const double c = 1 / std::sqrt(3.0);
      return {{c, c, c}, {c, -c, -c}, {-c, c, -c}, {-c, -c, c}};
    }
    case 5:
      return {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-0.5, s3, 0}, {-0.5, -s3, 0}};
    case 6:
      return {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    default:
      throw std::invalid_argument("limb_directions: limbs must be 0..6");
  }
}

TriangleMesh body_with_limbs(int limbs, int resolution) {
  if (resolution < 4) throw std::invalid_argument("body_with_limbs: resolution must be >= 4");
  const std::vector<Vec3> dirs = limb_directions(limbs);
  constexpr double kLimbRadius = 0.35, kTip = 2.8, kBlend = 0.3;
  const Vec3 body = limbs < 2 ? Vec3{1.4, 1.0, 0.85} : Vec3{1, 1, 1};
  const Sdf sdf = [=](Vec3 p) {
    double d = ellipsoid_sdf(p, body);
    for (Vec3 dir : dirs)
      d = smooth_min(d, capsule_sdf(p, dir * 0.5, dir * (kTip - kLimbRadius), kLimbRadius), kBlend);
    return d;
  };
  Vec3 hi = body, lo = Vec3{} - body;
  for (Vec3 dir : dirs) {
    const Vec3 t = dir * kTip;
    hi = {std::max(hi.x, t.x + kLimbRadius), std::max(hi.y, t.y + kLimbRadius),
          std::max(hi.z, t.z + kLimbRadius)};
    lo = {std::min(lo.x, t.x - kLimbRadius), std::min(lo.y, t.y - kLimbRadius),
          std::min(lo.z, t.z - kLimbRadius)};
  }
  return smooth_solid(sdf, lo, hi, 1.0 / resolution);
}

// ---- a body with a bent limb ------------------------------------------------------------------

namespace {

// body_with_bent_limb's dimensions. The test limb's centreline is parametrised by arc length s
// from the body surface (x = kBodySemiAxes.x, s = 0) to the tip's centre (s = kTestLimbLength - the
// tip radius); it starts inside the body at s = -0.5 so the blend hides its end.
constexpr Vec3 kBodySemiAxes{1.0, 1.1, 1.3};
constexpr double kReferenceRadius = 0.35, kReferenceTips[2] = {2.6, 3.2};
constexpr double kTestLimbLength = 3.0, kElbowLength = 1.0, kLimbBlend = 0.3;
constexpr double kCylinderRadius = 0.35, kTaperBase = 0.55, kTaperTip = 0.15;

double tip_radius(LimbProfile profile) {
  return profile == LimbProfile::cylinder ? kCylinderRadius : kTaperTip;
}

// Radius at arc length s along the test limb's centreline.
double limb_radius(LimbProfile profile, double s) {
  if (profile == LimbProfile::cylinder) return kCylinderRadius;
  const double t = std::clamp(s / (kTestLimbLength - kTaperTip), 0.0, 1.0);
  return kTaperBase + (kTaperTip - kTaperBase) * t;
}

// The test limb's centreline: a straight upper part along +x, a circular elbow arc of arc length
// kElbowLength centred on the limb's middle and turning by `bend` radians towards +z, and a
// straight forearm. Bending this way keeps the arc length, so only the elbow's inner and outer
// sides change length (by -+ radius * bend), as when a real limb bends.
struct BentCenterline {
  double bend = 0, s_elbow = 0, s_forearm = 0;  // the arc spans s in [s_elbow, s_forearm]
  Vec3 elbow_start, elbow_end, forearm_dir;

  explicit BentCenterline(double bend_degrees)
      : bend(bend_degrees * kPi / 180.0),
        s_elbow(0.5 * (kTestLimbLength - kElbowLength)),
        s_forearm(0.5 * (kTestLimbLength + kElbowLength)),
        elbow_start{kBodySemiAxes.x + s_elbow, 0, 0},
        elbow_end(elbow_start + arc_offset(kElbowLength)),
        forearm_dir{std::cos(bend), 0, std::sin(bend)} {}

  // Position on the elbow arc, `t` in [0, kElbowLength] past its start.
  Vec3 arc_offset(double t) const {
    if (std::abs(bend) < 1e-9) return {t, 0, 0};
    const double kappa = bend / kElbowLength, a = kappa * t;
    return {std::sin(a) / kappa, 0, (1 - std::cos(a)) / kappa};
  }

  Vec3 at(double s) const {
    if (s <= s_elbow) return elbow_start + Vec3{s - s_elbow, 0, 0};
    if (s <= s_forearm) return elbow_start + arc_offset(s - s_elbow);
    return elbow_end + forearm_dir * (s - s_forearm);
  }
};

// Distance from p to the segment a + dir * [0, length] (dir unit), and the parameter reached.
std::pair<double, double> segment_distance(Vec3 p, Vec3 a, Vec3 dir, double length) {
  const double t = std::clamp(dot(p - a, dir), 0.0, length);
  return {norm(p - (a + dir * t)), t};
}

// Signed distance (exact for the cylinder, close for the taper) to the test limb: the union of
// the tubes around its three centreline pieces, each with the radius of its closest point.
double bent_limb_sdf(Vec3 p, const BentCenterline& c, LimbProfile profile) {
  const double s_begin = -0.5, s_end = kTestLimbLength - tip_radius(profile);
  const auto [d_upper, t_upper] =
      segment_distance(p, c.at(s_begin), Vec3{1, 0, 0}, c.s_elbow - s_begin);
  double d = d_upper - limb_radius(profile, s_begin + t_upper);
  const auto [d_fore, t_fore] =
      segment_distance(p, c.elbow_end, c.forearm_dir, s_end - c.s_forearm);
  d = std::min(d, d_fore - limb_radius(profile, c.s_forearm + t_fore));
  double t = 0;  // arc length past the elbow start of the elbow's closest point
  if (std::abs(c.bend) < 1e-9) {
    t = segment_distance(p, c.elbow_start, Vec3{1, 0, 0}, kElbowLength).second;
  } else {
    // Closest point on the arc's circle (centre above the elbow start, in the xz plane), with the
    // angle clamped to the arc: a clamped end is also an end of a straight piece, so the minimum
    // over the pieces stays the distance to the whole centreline.
    const double radius = kElbowLength / c.bend;
    const Vec3 centre = c.elbow_start + Vec3{0, 0, radius};
    t = std::clamp(std::atan2(p.x - centre.x, centre.z - p.z), 0.0, c.bend) * radius;
  }
  return std::min(d, norm(p - c.at(c.s_elbow + t)) - limb_radius(profile, c.s_elbow + t));
}

std::array<Vec3, 2> reference_limb_directions() {
  const double s3 = std::sqrt(3.0) / 2;
  return {Vec3{-0.5, s3, 0}, Vec3{-0.5, -s3, 0}};
}

}  // namespace

std::vector<Vec3> reference_limb_tips() {
  const auto dirs = reference_limb_directions();
  return {dirs[0] * kReferenceTips[0], dirs[1] * kReferenceTips[1]};
}

Vec3 bent_limb_tip(double bend_degrees) {
  const BentCenterline c(bend_degrees);
  return c.at(kTestLimbLength);  // the tip's centre plus the tip radius, along the forearm
}

TriangleMesh body_with_bent_limb(double bend_degrees, LimbProfile profile, int resolution) {
  if (resolution < 4) throw std::invalid_argument("body_with_bent_limb: resolution must be >= 4");
  if (!(bend_degrees >= 0 && bend_degrees <= 120))
    throw std::invalid_argument("body_with_bent_limb: bend must be 0..120 degrees");
  const BentCenterline centerline(bend_degrees);
  const auto dirs = reference_limb_directions();
  const Sdf sdf = [=](Vec3 p) {
    double d = ellipsoid_sdf(p, kBodySemiAxes);
    for (int i = 0; i < 2; ++i)
      d = smooth_min(d,
                     capsule_sdf(p, dirs[i] * 0.5, dirs[i] * (kReferenceTips[i] - kReferenceRadius),
                                 kReferenceRadius),
                     kLimbBlend);
    return smooth_min(d, bent_limb_sdf(p, centerline, profile), kLimbBlend);
  };
  // One voxel grid for every bend and profile: the body, the reference tips and the test limb's
  // centreline at all allowed bends, padded by the largest radius. With the same grid, the body
  // and the reference limbs are voxelised identically whatever the test limb does, so bending
  // changes nothing far from it.
  Vec3 lo = Vec3{} - kBodySemiAxes, hi = kBodySemiAxes;
  auto include = [&](Vec3 q, double pad) {
    lo = {std::min(lo.x, q.x - pad), std::min(lo.y, q.y - pad), std::min(lo.z, q.z - pad)};
    hi = {std::max(hi.x, q.x + pad), std::max(hi.y, q.y + pad), std::max(hi.z, q.z + pad)};
  };
  for (Vec3 tip : reference_limb_tips()) include(tip, 0);
  for (int bend = 0; bend <= 120; bend += 5) {
    const BentCenterline c(bend);
    for (int i = 0; i <= 32; ++i) include(c.at(kTestLimbLength * i / 32), kTaperBase);
  }
  return smooth_solid(sdf, lo, hi, 1.0 / resolution);
}

// ---- tubes --------------------------------------------------------------------------------------

TriangleMesh tube(const std::vector<Vec3>& centerline, const std::vector<double>& radii,
                  int segments, int cap_rings) {
  const int n = static_cast<int>(centerline.size());
  if (n < 2 || radii.size() != centerline.size() || segments < 3 || cap_rings < 1)
    throw std::invalid_argument("tube: need >= 2 points, one radius each, >= 3 segments");
  std::vector<Vec3> tangent(n);
  for (int i = 0; i < n; ++i)
    tangent[i] = normalized(centerline[std::min(i + 1, n - 1)] - centerline[std::max(i - 1, 0)]);
  // Initial normal: any unit vector orthogonal to the first tangent.
  std::vector<Vec3> normal(n);
  {
    const Vec3 t = tangent[0];
    const Vec3 helper = std::abs(t.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
    normal[0] = normalized(cross(cross(t, helper), t));
  }
  // Rotation-minimising frames by double reflection (Wang, Juettler, Zheng, Liu 2008).
  for (int i = 0; i + 1 < n; ++i) {
    const Vec3 v1 = centerline[i + 1] - centerline[i];
    const double c1 = dot(v1, v1);
    const Vec3 rl = normal[i] - v1 * (2 / c1 * dot(v1, normal[i]));
    const Vec3 tl = tangent[i] - v1 * (2 / c1 * dot(v1, tangent[i]));
    const Vec3 v2 = tangent[i + 1] - tl;
    const double c2 = dot(v2, v2);
    Vec3 r = c2 > 1e-300 ? rl - v2 * (2 / c2 * dot(v2, rl)) : rl;
    // Re-orthonormalise against round-off.
    r = normalized(r - tangent[i + 1] * dot(r, tangent[i + 1]));
    normal[i + 1] = r;
  }
  TriangleMesh mesh;
  auto ring = [&](Vec3 centre, Vec3 t, Vec3 r, double radius) {
    const Vec3 s = cross(t, r);  // (r, s, t) right-handed
    const int first = mesh.vertex_count();
    for (int j = 0; j < segments; ++j) {
      const double a = 2 * kPi * j / segments;
      mesh.positions.push_back(centre + (r * std::cos(a) + s * std::sin(a)) * radius);
    }
    return first;
  };
  // Quad strip between rings `a` and `b`, where b lies further along +t than a.
  auto strip = [&](int a, int b) {
    for (int j = 0; j < segments; ++j) {
      const int j1 = (j + 1) % segments;
      mesh.triangles.push_back({a + j, a + j1, b + j1});
      mesh.triangles.push_back({a + j, b + j1, b + j});
    }
  };
  std::vector<int> rings(n);
  for (int i = 0; i < n; ++i) rings[i] = ring(centerline[i], tangent[i], normal[i], radii[i]);
  for (int i = 0; i + 1 < n; ++i) strip(rings[i], rings[i + 1]);
  // Start cap: latitude rings going backwards along -t, then the pole.
  {
    const Vec3 c = centerline[0], t = tangent[0], r = normal[0];
    const double rad = radii[0];
    int prev = rings[0];
    for (int m = 1; m < cap_rings; ++m) {
      const double phi = 0.5 * kPi * m / cap_rings;
      const int cur = ring(c - t * (rad * std::sin(phi)), t, r, rad * std::cos(phi));
      strip(cur, prev);
      prev = cur;
    }
    const int pole = mesh.vertex_count();
    mesh.positions.push_back(c - t * rad);
    for (int j = 0; j < segments; ++j)
      mesh.triangles.push_back({pole, prev + (j + 1) % segments, prev + j});
  }
  // End cap.
  {
    const Vec3 c = centerline[n - 1], t = tangent[n - 1], r = normal[n - 1];
    const double rad = radii[n - 1];
    int prev = rings[n - 1];
    for (int m = 1; m < cap_rings; ++m) {
      const double phi = 0.5 * kPi * m / cap_rings;
      const int cur = ring(c + t * (rad * std::sin(phi)), t, r, rad * std::cos(phi));
      strip(prev, cur);
      prev = cur;
    }
    const int pole = mesh.vertex_count();
    mesh.positions.push_back(c + t * rad);
    for (int j = 0; j < segments; ++j)
      mesh.triangles.push_back({prev + j, prev + (j + 1) % segments, pole});
  }
  return mesh;
}

namespace {

// Centreline of arc length 5 sampled uniformly, with ring spacing about equal to the spacing
// around a tube of radius 0.5 with `segments` segments.
int limb_samples(int segments) {
  const double spacing = 2 * kPi * 0.5 / segments;
  return static_cast<int>(std::ceil(5.0 / spacing)) + 1;
}

}  // namespace

TriangleMesh limb(double bend_degrees, int resolution) {
  if (resolution < 8) throw std::invalid_argument("limb: resolution must be >= 8");
  constexpr double kLength = 5.0, kRadius = 0.5;
  const double s1 = kLength / 3, s2 = 2 * kLength / 3;
  const double bend = bend_degrees * kPi / 180.0;
  const double kappa = bend / (s2 - s1);
  auto arc_point = [&](double s) -> Vec3 {  // position on the arc part, s in [0, s2 - s1]
    if (std::abs(kappa) < 1e-12) return {s, 0, 0};
    const double a = kappa * s;
    return {std::sin(a) / kappa, (1 - std::cos(a)) / kappa, 0};
  };
  const Vec3 p1{s1, 0, 0};
  const Vec3 p2 = p1 + arc_point(s2 - s1);
  const Vec3 dir2{std::cos(bend), std::sin(bend), 0};
  const int n = limb_samples(resolution);
  std::vector<Vec3> centerline;
  for (int i = 0; i < n; ++i) {
    const double s = kLength * i / (n - 1);
    if (s <= s1)
      centerline.push_back({s, 0, 0});
    else if (s <= s2)
      centerline.push_back(p1 + arc_point(s - s1));
    else
      centerline.push_back(p2 + dir2 * (s - s2));
  }
  return tube(centerline, std::vector<double>(n, kRadius), resolution, std::max(2, resolution / 4));
}

TriangleMesh tapered_limb(int resolution) {
  if (resolution < 8) throw std::invalid_argument("tapered_limb: resolution must be >= 8");
  // Radius r(s) = 1 - 0.16 s over s in [0, 5]. Rings are spaced like the vertices around them
  // (ds = 2 pi r / resolution), i.e. uniformly in log r: r = 5^-u, s = (1 - r) / 0.16, u in [0, 1].
  const double total = std::log(5.0) / 0.16;  // integral of ds / r
  const int n = static_cast<int>(std::ceil(resolution * total / (2 * kPi))) + 1;
  std::vector<Vec3> centerline;
  std::vector<double> radii;
  for (int i = 0; i < n; ++i) {
    const double r = std::pow(5.0, -double(i) / (n - 1));
    centerline.push_back({(1 - r) / 0.16, 0, 0});
    radii.push_back(r);
  }
  return tube(centerline, radii, resolution, std::max(2, resolution / 4));
}

// ---- transforms and measures -------------------------------------------------------------------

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

int euler_characteristic(const TriangleMesh& mesh) {
  std::vector<std::uint64_t> edges;
  edges.reserve(mesh.triangles.size() * 3);
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) edges.push_back(edge_key(t[k], t[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  const auto e = std::unique(edges.begin(), edges.end()) - edges.begin();
  return mesh.vertex_count() - static_cast<int>(e) + mesh.triangle_count();
}

double signed_volume(const TriangleMesh& mesh) {
  double v = 0;
  for (const Triangle& t : mesh.triangles)
    v += dot(mesh.positions[t[0]], cross(mesh.positions[t[1]], mesh.positions[t[2]]));
  return v / 6.0;
}

}  // namespace reebdex::shapes
