// The generated shapes are what they claim: closed, manifold, outward oriented, of the right
// topology and size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

constexpr double kPi = std::numbers::pi;

std::uint64_t directed(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

// Every undirected edge in exactly two triangles, once in each direction (closed, consistently
// oriented), no degenerate index triples, and every vertex's link one single cycle (vertex
// manifold). Returns "" or the first defect found.
std::string closed_manifold_defect(const TriangleMesh& mesh) {
  std::map<std::uint64_t, int> count;
  for (const Triangle& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= mesh.vertex_count()) return "index out of range";
      if (t[k] == t[(k + 1) % 3]) return "degenerate triangle";
      ++count[directed(t[k], t[(k + 1) % 3])];
    }
  }
  for (auto [e, c] : count) {
    const int a = static_cast<int>(e >> 32), b = static_cast<int>(e & 0xffffffffu);
    if (c != 1)
      return "directed edge " + std::to_string(a) + "->" + std::to_string(b) + " used " +
             std::to_string(c) + " times";
    if (!count.count(directed(b, a)))
      return "edge " + std::to_string(a) + "-" + std::to_string(b) + " is a boundary edge";
  }
  // Link of each vertex: for triangle (a, b, c) the link of a has the arc b -> c.
  std::vector<std::vector<std::pair<int, int>>> link(mesh.vertex_count());
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) link[t[k]].push_back({t[(k + 1) % 3], t[(k + 2) % 3]});
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const auto& arcs = link[v];
    if (arcs.empty()) return "isolated vertex " + std::to_string(v);
    std::map<int, int> next;
    for (auto [b, c] : arcs) next[b] = c;
    int steps = 0, at = arcs[0].first;
    do {
      at = next[at];
      ++steps;
    } while (at != arcs[0].first && steps <= static_cast<int>(arcs.size()));
    if (steps != static_cast<int>(arcs.size()))
      return "vertex " + std::to_string(v) + " is not manifold (link is not one cycle)";
  }
  return "";
}

int boundary_edge_count(const TriangleMesh& mesh) {
  std::map<std::uint64_t, int> count;
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++count[directed(t[k], t[(k + 1) % 3])];
  int boundary = 0;
  for (auto [e, c] : count) {
    EXPECT_EQ(c, 1);
    const int a = static_cast<int>(e >> 32), b = static_cast<int>(e & 0xffffffffu);
    if (!count.count(directed(b, a))) ++boundary;
  }
  return boundary;
}

// Worst angle between the normals of two triangles sharing an edge (degrees): small for a
// smooth-looking surface, and below 90 means no fold-over.
double max_dihedral_turn_degrees(const TriangleMesh& mesh) {
  std::map<std::uint64_t, int> face_of;
  std::vector<Vec3> normal;
  for (int f = 0; f < mesh.triangle_count(); ++f) {
    const Triangle& t = mesh.triangles[f];
    const Vec3 n = cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                         mesh.positions[t[2]] - mesh.positions[t[0]]);
    normal.push_back(n * (1.0 / norm(n)));
    for (int k = 0; k < 3; ++k) face_of[directed(t[k], t[(k + 1) % 3])] = f;
  }
  double worst = 0;
  for (auto [e, f] : face_of) {
    const int a = static_cast<int>(e >> 32), b = static_cast<int>(e & 0xffffffffu);
    auto it = face_of.find(directed(b, a));
    if (it == face_of.end()) continue;
    const double c = std::clamp(dot(normal[f], normal[it->second]), -1.0, 1.0);
    worst = std::max(worst, std::acos(c) * 180 / kPi);
  }
  return worst;
}

void expect_closed_outward(const TriangleMesh& mesh, const std::string& name) {
  SCOPED_TRACE(name);
  EXPECT_EQ(closed_manifold_defect(mesh), "");
  EXPECT_GT(shapes::signed_volume(mesh), 0.0);
}

TEST(shapes, IcosphereCountsAndGeometry) {
  for (int s = 0; s <= 5; ++s) {
    const TriangleMesh m = shapes::icosphere(s);
    EXPECT_EQ(m.vertex_count(), 10 * (1 << (2 * s)) + 2);
    EXPECT_EQ(m.triangle_count(), 20 * (1 << (2 * s)));
    expect_closed_outward(m, "icosphere " + std::to_string(s));
    EXPECT_EQ(shapes::euler_characteristic(m), 2);
  }
  const TriangleMesh m = shapes::icosphere(5, 2.0);
  EXPECT_EQ(m.vertex_count(), 10242);
  for (const Vec3& p : m.positions) EXPECT_NEAR(norm(p), 2.0, 1e-12);
  EXPECT_NEAR(surface_area(m), 4 * kPi * 4, 4 * kPi * 4 * 2e-3);
  EXPECT_NEAR(shapes::signed_volume(m), 4.0 / 3 * kPi * 8, 4.0 / 3 * kPi * 8 * 3e-3);
}

TEST(shapes, Torus) {
  const TriangleMesh m = shapes::uv_torus(64, 32, 2.0, 0.5);
  EXPECT_EQ(m.vertex_count(), 64 * 32);
  expect_closed_outward(m, "torus");
  EXPECT_EQ(shapes::euler_characteristic(m), 0);
  EXPECT_NEAR(surface_area(m), 4 * kPi * kPi * 2.0 * 0.5, 4 * kPi * kPi * 1.0 * 5e-3);
  EXPECT_NEAR(shapes::signed_volume(m), 2 * kPi * kPi * 2.0 * 0.25, 2 * kPi * kPi * 0.5 * 0.015);
}

TEST(shapes, GenusSurfaces) {
  for (int g = 0; g <= 4; ++g) {
    const TriangleMesh m = shapes::genus_surface(g, 10);
    std::printf("genus_surface(%d, 10): %d vertices, %d triangles, max dihedral turn %.1f deg\n", g,
                m.vertex_count(), m.triangle_count(), max_dihedral_turn_degrees(m));
    expect_closed_outward(m, "genus " + std::to_string(g));
    EXPECT_EQ(shapes::euler_characteristic(m), 2 - 2 * g) << "genus " << g;
    EXPECT_GE(m.vertex_count(), 3000);
    EXPECT_LE(m.vertex_count(), 10000);
    EXPECT_LT(max_dihedral_turn_degrees(m), 60.0);
  }
  // Coarser and finer resolutions keep the topology.
  for (int res : {6, 14}) {
    const TriangleMesh m = shapes::genus_surface(3, res);
    expect_closed_outward(m, "genus 3 at resolution " + std::to_string(res));
    EXPECT_EQ(shapes::euler_characteristic(m), -4);
  }
}

TEST(shapes, BodyWithLimbs) {
  for (int k = 0; k <= 6; ++k) {
    const TriangleMesh m = shapes::body_with_limbs(k, 12);
    std::printf("body_with_limbs(%d, 12): %d vertices, max dihedral turn %.1f deg\n", k,
                m.vertex_count(), max_dihedral_turn_degrees(m));
    expect_closed_outward(m, "limbs " + std::to_string(k));
    EXPECT_EQ(shapes::euler_characteristic(m), 2);
    EXPECT_LT(max_dihedral_turn_degrees(m), 60.0);
    // Each limb reaches out to its tip (2.8 from the centre, a little less after smoothing).
    for (Vec3 d : shapes::limb_directions(k)) {
      double reach = 0;
      for (const Vec3& p : m.positions) reach = std::max(reach, dot(p, d));
      EXPECT_GT(reach, 2.6);
      EXPECT_LT(reach, 2.9);
    }
  }
}

TEST(shapes, BodyWithBentLimb) {
  using shapes::LimbProfile;
  for (LimbProfile profile : {LimbProfile::cylinder, LimbProfile::tapered}) {
    const char* name = profile == LimbProfile::cylinder ? "cylinder" : "tapered";
    const TriangleMesh straight = shapes::body_with_bent_limb(0, profile, 16);
    const TriangleMesh bent = shapes::body_with_bent_limb(90, profile, 16);
    std::printf(
        "body_with_bent_limb(0 / 90, %s, 16): %d / %d vertices, area %.3f / %.3f, "
        "max dihedral turn %.1f / %.1f deg\n",
        name, straight.vertex_count(), bent.vertex_count(), surface_area(straight),
        surface_area(bent), max_dihedral_turn_degrees(straight), max_dihedral_turn_degrees(bent));
    for (const auto& [mesh, bend] : {std::pair{&straight, 0.0}, std::pair{&bent, 90.0}}) {
      SCOPED_TRACE(std::string(name) + " bent by " + std::to_string(bend));
      expect_closed_outward(*mesh, "body with bent limb");
      EXPECT_EQ(shapes::euler_characteristic(*mesh), 2);
      EXPECT_LT(max_dihedral_turn_degrees(*mesh), 60.0);
      // The tip is on the surface: the mesh's farthest point along the forearm is there.
      const Vec3 tip = shapes::bent_limb_tip(bend);
      const Vec3 dir{std::cos(bend * kPi / 180), 0, std::sin(bend * kPi / 180)};
      double reach = -1e9, nearest = 1e9;
      for (const Vec3& p : mesh->positions) {
        reach = std::max(reach, dot(p - tip, dir));
        nearest = std::min(nearest, norm(p - tip));
      }
      EXPECT_NEAR(reach, 0.0, 0.05);
      EXPECT_LT(nearest, 0.1);
    }
    // Bending moves the limb, it does not grow or shrink it (the voxel boundaries differ, so
    // vertex counts match only closely).
    EXPECT_NEAR(bent.vertex_count(), straight.vertex_count(), 0.03 * straight.vertex_count());
    EXPECT_NEAR(surface_area(bent), surface_area(straight), 0.02 * surface_area(straight));
  }
  // The profiles are clearly different shapes of the same length.
  const TriangleMesh cylinder = shapes::body_with_bent_limb(0, LimbProfile::cylinder, 16);
  const TriangleMesh tapered = shapes::body_with_bent_limb(0, LimbProfile::tapered, 16);
  double x_cylinder = 0, x_tapered = 0;
  for (const Vec3& p : cylinder.positions) x_cylinder = std::max(x_cylinder, p.x);
  for (const Vec3& p : tapered.positions) x_tapered = std::max(x_tapered, p.x);
  EXPECT_NEAR(x_tapered, x_cylinder, 0.02);
  // Radius of the straight limb's cross-section at x (its surface points' largest |y| there).
  auto radius_at = [](const TriangleMesh& m, double x) {
    double r = 0;
    for (const Vec3& p : m.positions)
      if (std::abs(p.x - x) < 0.05) r = std::max(r, std::abs(p.y));
    return r;
  };
  // Thick near the body (1.5, half a unit out) and thin near the tip (3.5) when tapered.
  EXPECT_NEAR(radius_at(cylinder, 1.5), 0.35, 0.03);
  EXPECT_NEAR(radius_at(cylinder, 3.5), 0.35, 0.03);
  EXPECT_NEAR(radius_at(tapered, 1.5), 0.48, 0.03);
  EXPECT_NEAR(radius_at(tapered, 3.5), 0.20, 0.03);
  // The reference limbs' tips are where they are said to be.
  for (Vec3 tip : shapes::reference_limb_tips()) {
    double nearest = 1e9;
    for (const Vec3& p : cylinder.positions) nearest = std::min(nearest, norm(p - tip));
    EXPECT_LT(nearest, 0.1);
  }
}

TEST(shapes, TubeCountsAndVolume) {
  const std::vector<Vec3> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  const TriangleMesh m = shapes::tube(line, {0.5, 0.5, 0.5, 0.5}, 48, 12);
  EXPECT_EQ(m.vertex_count(), 4 * 48 + 2 * (11 * 48 + 1));
  expect_closed_outward(m, "tube");
  EXPECT_EQ(shapes::euler_characteristic(m), 2);
  // Cylinder of length 3 plus a ball of radius 0.5.
  const double volume = kPi * 0.25 * 3 + 4.0 / 3 * kPi * 0.125;
  EXPECT_NEAR(shapes::signed_volume(m), volume, volume * 0.01);
  // The ends are the poles.
  EXPECT_NEAR(m.positions[4 * 48 + 11 * 48].x, -0.5, 1e-12);
  EXPECT_NEAR(m.positions.back().x, 3.5, 1e-12);
}

TEST(shapes, TubeAlongACurveDoesNotTwist) {
  // A helix: rotation-minimising frames keep quads close to rectangles (no shear from twisting).
  std::vector<Vec3> line;
  for (int i = 0; i <= 200; ++i) {
    const double a = 4 * kPi * i / 200;
    line.push_back({2 * std::cos(a), 2 * std::sin(a), 0.5 * a});
  }
  const TriangleMesh m = shapes::tube(line, std::vector<double>(line.size(), 0.3), 24, 6);
  expect_closed_outward(m, "helix tube");
  EXPECT_EQ(shapes::euler_characteristic(m), 2);
  // Consecutive ring vertices j of rings i and i+1 stay close (no twist between rings).
  double worst = 0;
  for (int i = 0; i + 1 < static_cast<int>(line.size()); ++i)
    for (int j = 0; j < 24; ++j)
      worst = std::max(worst, norm(m.positions[(i + 1) * 24 + j] - m.positions[i * 24 + j]));
  const double step = norm(line[1] - line[0]);
  EXPECT_LT(worst, 1.5 * step);
}

TEST(shapes, LimbsBentAndStraight) {
  for (int res : {16, 32, 64}) {
    const TriangleMesh straight = shapes::limb(0, res);
    const TriangleMesh bent = shapes::limb(90, res);
    std::printf("limb(*, %d): %d vertices; tapered_limb(%d): %d vertices\n", res,
                straight.vertex_count(), res, shapes::tapered_limb(res).vertex_count());
    expect_closed_outward(straight, "straight limb");
    expect_closed_outward(bent, "bent limb");
    EXPECT_EQ(straight.vertex_count(), bent.vertex_count());
    EXPECT_EQ(straight.triangle_count(), bent.triangle_count());
    const double a0 = surface_area(straight), a90 = surface_area(bent);
    EXPECT_NEAR(a90, a0, 0.01 * a0) << "resolution " << res;
    // Length 6 and radius 0.5: area of a cylinder of length 5 plus a sphere of radius 0.5.
    EXPECT_NEAR(a0, 2 * kPi * 0.5 * 5 + 4 * kPi * 0.25, 0.02 * a0);
    double xmin = 1e9, xmax = -1e9;
    for (const Vec3& p : straight.positions) {
      xmin = std::min(xmin, p.x);
      xmax = std::max(xmax, p.x);
    }
    EXPECT_NEAR(xmax - xmin, 6.0, 1e-9);
    // The bent limb's far end points along +y.
    const Vec3 tip = bent.positions.back();
    EXPECT_GT(tip.y, 2.0);
  }
  const TriangleMesh l45 = shapes::limb(45, 32);
  expect_closed_outward(l45, "limb 45");
  const TriangleMesh tapered = shapes::tapered_limb(32);
  expect_closed_outward(tapered, "tapered limb");
  EXPECT_EQ(shapes::euler_characteristic(tapered), 2);
  // Clearly different: far more area and volume than the uniform limb.
  EXPECT_GT(surface_area(tapered), 1.3 * surface_area(shapes::limb(0, 32)));
}

TEST(shapes, FlatDisk) {
  const TriangleMesh m = shapes::flat_disk(20, 6, 2.0);
  EXPECT_EQ(m.vertex_count(), 1 + 6 * 20 * 21 / 2);
  EXPECT_EQ(m.positions[0].x, 0.0);
  EXPECT_EQ(m.positions[0].y, 0.0);
  EXPECT_EQ(boundary_edge_count(m), 6 * 20);
  EXPECT_EQ(shapes::euler_characteristic(m), 1);
  for (const Triangle& t : m.triangles) {
    const Vec3 n =
        cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
    EXPECT_GT(n.z, 0.0);
  }
  EXPECT_NEAR(surface_area(m), kPi * 4, kPi * 4 * 0.01);
  for (const Vec3& p : m.positions) EXPECT_EQ(p.z, 0.0);
}

TEST(shapes, Cone) {
  const double r = 1.0, h = 2.0, slant = std::sqrt(r * r + h * h);
  const TriangleMesh m = shapes::cone(r, h, 30, 120);
  EXPECT_EQ(m.positions[0].z, h);
  EXPECT_EQ(shapes::euler_characteristic(m), 1);
  EXPECT_EQ(boundary_edge_count(m), 120);
  EXPECT_NEAR(surface_area(m), kPi * r * slant, kPi * r * slant * 0.01);
  for (const Triangle& t : m.triangles) {
    const Vec3 c = (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) * (1.0 / 3);
    const Vec3 n =
        cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
    EXPECT_GT(n.x * c.x + n.y * c.y, 0.0);  // away from the axis
    EXPECT_GT(n.z, 0.0);
  }
  // Vertices lie on the cone.
  for (const Vec3& p : m.positions) EXPECT_NEAR(std::hypot(p.x, p.y), r * (1 - p.z / h), 1e-12);
}

TEST(shapes, TransformsAndRenumbering) {
  const TriangleMesh base = shapes::genus_surface(1, 8);
  const auto rot = shapes::rotation_matrix({1, 2, 3}, 0.7);
  // Orthonormal, determinant +1.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double d = 0;
      for (int k = 0; k < 3; ++k) d += rot[i * 3 + k] * rot[j * 3 + k];
      EXPECT_NEAR(d, i == j ? 1.0 : 0.0, 1e-12);
    }
  const auto axis_fixed = shapes::transformed({{{1, 2, 3}}, {}}, rot, {}, 1.0);
  EXPECT_NEAR(axis_fixed.positions[0].x, 1, 1e-12);
  EXPECT_NEAR(axis_fixed.positions[0].y, 2, 1e-12);
  EXPECT_NEAR(axis_fixed.positions[0].z, 3, 1e-12);

  const TriangleMesh moved = shapes::transformed(base, rot, {5, -3, 2}, 2.5);
  expect_closed_outward(moved, "moved");
  EXPECT_NEAR(surface_area(moved), surface_area(base) * 6.25, surface_area(base) * 1e-9);
  EXPECT_NEAR(shapes::signed_volume(moved), shapes::signed_volume(base) * 2.5 * 2.5 * 2.5,
              shapes::signed_volume(base) * 1e-9);

  const TriangleMesh r = shapes::renumbered(base, 42);
  expect_closed_outward(r, "renumbered");
  EXPECT_EQ(shapes::euler_characteristic(r), 0);
  EXPECT_NEAR(surface_area(r), surface_area(base), surface_area(base) * 1e-12);
  const std::vector<int> perm = shapes::renumbering_permutation(base.vertex_count(), 42);
  for (int i = 0; i < base.vertex_count(); ++i) {
    EXPECT_EQ(r.positions[perm[i]].x, base.positions[i].x);
    EXPECT_EQ(r.positions[perm[i]].z, base.positions[i].z);
  }
  // Something actually moved, and the corners were rotated somewhere.
  int moved_vertices = 0;
  for (int i = 0; i < base.vertex_count(); ++i) moved_vertices += perm[i] != i;
  EXPECT_GT(moved_vertices, base.vertex_count() / 2);
  // Deterministic.
  const TriangleMesh again = shapes::renumbered(base, 42);
  EXPECT_EQ(again.triangles, r.triangles);
  EXPECT_NE(shapes::renumbered(base, 43).triangles, r.triangles);
}

TEST(shapes, EulerCharacteristicOfSimpleMeshes) {
  TriangleMesh tetra;
  tetra.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetra.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  EXPECT_EQ(shapes::euler_characteristic(tetra), 2);
  expect_closed_outward(tetra, "tetrahedron");
  EXPECT_NEAR(shapes::signed_volume(tetra), 1.0 / 6, 1e-15);
}

}  // namespace
}  // namespace reebdex
