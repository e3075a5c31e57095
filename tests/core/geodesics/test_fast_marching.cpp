// Fast marching geodesic distances against analytic answers, and their invariances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>
#include <vector>

#include "core/geodesics/fast_marching.h"
#include "core/mesh/mesh.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> from(const FastMarchingSolver& solver, int source, double max_distance = kInf) {
  return solver.distances(std::span<const int>(&source, 1), max_distance);
}

struct ErrorStats {
  double mean = 0, max = 0;
};

// Relative error of d against exact (positive) distances, skipping exact distances <= skip.
template <class Exact>
ErrorStats relative_error(const std::vector<double>& d, int n, Exact exact, double skip = 1e-9) {
  ErrorStats e;
  int count = 0;
  for (int v = 0; v < n; ++v) {
    const double x = exact(v);
    if (x <= skip) continue;
    const double r = std::abs(d[v] - x) / x;
    e.mean += r;
    e.max = std::max(e.max, r);
    ++count;
  }
  e.mean /= count;
  return e;
}

double max_edge_length(const TriangleMesh& m) {
  double l = 0;
  for (const Triangle& t : m.triangles)
    for (int k = 0; k < 3; ++k)
      l = std::max(l, norm(m.positions[t[k]] - m.positions[t[(k + 1) % 3]]));
  return l;
}

// A planar strip of isosceles triangles with an obtuse apex angle (2 atan(0.5 / dy) = 127
// degrees for dy = 0.25): rows of vertices at x = i + (j odd ? 0.5 : 0), y = j dy.
TriangleMesh obtuse_grid(int nx, int ny, double dy) {
  TriangleMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      m.positions.push_back({i + 0.5 * (j % 2) - 0.5 * nx, (j - 0.5 * ny) * dy, 0});
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (j % 2 == 0) {
        m.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        m.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      }
    }
  return m;
}

TEST(fast_marching, IcosphereGreatCircleDistances) {
  const TriangleMesh sphere = shapes::icosphere(5);
  ASSERT_EQ(sphere.vertex_count(), 10242);
  const FastMarchingSolver solver(sphere);
  // 0 and 5 are icosahedron vertices (valence 5), the others valence 6.
  for (int source : {0, 5, 100, 777, 5000, 10241}) {
    const std::vector<double> d = from(solver, source);
    const Vec3 q = sphere.positions[source];
    const ErrorStats e = relative_error(d, sphere.vertex_count(), [&](int v) {
      return v == source ? 0.0 : std::acos(std::clamp(dot(sphere.positions[v], q), -1.0, 1.0));
    });
    std::printf("icosphere(5), source %5d: mean relative error %.4f %%, max %.3f %%\n", source,
                100 * e.mean, 100 * e.max);
    EXPECT_LT(e.mean, 0.01) << "source " << source;  // the bar: 1 %
    // What this update gives (about 0.15 %); the plain plane-wave Kimmel-Sethian update gives
    // 0.75-0.96 % here, so this also guards against falling back to it.
    EXPECT_LT(e.mean, 0.004) << "source " << source;
    EXPECT_EQ(d[source], 0.0);
  }
}

TEST(fast_marching, FlatDiskIsEuclidean) {
  const TriangleMesh disk = shapes::flat_disk(48, 6, 1.0);
  const FastMarchingSolver solver(disk);
  for (int source : {0, 1000, 5000}) {
    const std::vector<double> d = from(solver, source);
    const ErrorStats e = relative_error(d, disk.vertex_count(), [&](int v) {
      return norm(disk.positions[v] - disk.positions[source]);
    });
    std::printf("flat_disk(48, 6, 1), source %d: mean relative error %.5f %%, max %.4f %%\n",
                source, 100 * e.mean, 100 * e.max);
    EXPECT_LT(e.mean, 0.01);
    if (source == 0) {
      EXPECT_LT(e.max, 0.01);  // from the centre every path is a straight ray
    }
  }
}

TEST(fast_marching, ObtuseTrianglesAreUnfolded) {
  // Every triangle has a 127 degree angle: without the virtual edges these corners would only get
  // Dijkstra edge updates, several percent off. With them the plane is reproduced.
  const TriangleMesh grid = obtuse_grid(60, 240, 0.25);
  const FastMarchingSolver solver(grid);
  EXPECT_GT(solver.stats().obtuse_corners, grid.triangle_count() / 2);
  // All interior obtuse corners find a splitting vertex; only some next to the boundary cannot.
  EXPECT_GT(solver.stats().virtual_edges, solver.stats().obtuse_corners * 9 / 10);
  const int centre = 120 * 61 + 30;
  ASSERT_NEAR(norm(grid.positions[centre]), 0.0, 1e-12);
  const std::vector<double> d = from(solver, centre);
  const ErrorStats e = relative_error(d, grid.vertex_count(), [&](int v) {
    return norm(grid.positions[v] - grid.positions[centre]);
  });
  std::printf(
      "obtuse grid (%d obtuse corners, %d virtual edges): mean relative error %.5f %%, "
      "max %.4f %%\n",
      solver.stats().obtuse_corners, solver.stats().virtual_edges, 100 * e.mean, 100 * e.max);
  EXPECT_LT(e.mean, 0.01);
  EXPECT_LT(e.max, 0.02);
}

TEST(fast_marching, ConeFromApexIsSlantDistance) {
  // Geodesics from the apex are the straight generators: distance = |p - apex|.
  const TriangleMesh cone = shapes::cone(1.0, 2.0, 48, 256);
  const FastMarchingSolver solver(cone);
  const std::vector<double> d = from(solver, 0);
  const ErrorStats e = relative_error(
      d, cone.vertex_count(), [&](int v) { return norm(cone.positions[v] - cone.positions[0]); });
  std::printf("cone(1, 2, 48, 256) from the apex: mean relative error %.4f %%, max %.3f %%\n",
              100 * e.mean, 100 * e.max);
  EXPECT_LT(e.mean, 0.01);
}

TEST(fast_marching, MultiSourceVersusMinimumOfSingleSources) {
  // Honest statement of what holds. A multi-source run is one sweep; where two fronts meet (near
  // the bisector of two sources) a triangle update never combines values of different fronts
  // (that would fit a meaningless virtual source and underestimate), so those vertices get fewer
  // updates than in the single-source runs. Hence: never below the minimum of the single-source
  // runs, equal to it within 1e-9 (mostly bit-identical; a few differ by ~1e-12 through far
  // dependencies) wherever the nearest source wins by a few edge lengths, and slightly above it
  // (up to about 1.4 %) at some vertices near the bisectors.
  struct Case {
    const char* name;
    TriangleMesh mesh;
    std::vector<int> sources;
  };
  const Case cases[] = {
      {"icosphere(5)", shapes::icosphere(5), {0, 3000, 7000}},
      {"body_with_limbs(4, 12)", shapes::body_with_limbs(4, 12), {10, 2000, 4000}},
      {"genus_surface(2, 10)", shapes::genus_surface(2, 10), {0, 1500, 3000, 3500}}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const FastMarchingSolver solver(c.mesh);
    const std::vector<double> multi = solver.distances(c.sources);
    const int n = c.mesh.vertex_count();
    std::vector<double> best(n, kInf), second(n, kInf);
    for (int s : c.sources) {
      const std::vector<double> d = from(solver, s);
      for (int v = 0; v < n; ++v) {
        if (d[v] < best[v]) {
          second[v] = best[v];
          best[v] = d[v];
        } else {
          second[v] = std::min(second[v], d[v]);
        }
      }
    }
    const double margin = 4 * max_edge_length(c.mesh);
    int equal = 0, deep = 0, deep_equal = 0;
    double max_rel = 0, mean_rel = 0;
    for (int v = 0; v < n; ++v) {
      EXPECT_GE(multi[v], best[v]) << "vertex " << v;
      equal += multi[v] == best[v];
      if (best[v] > 0) {
        const double r = (multi[v] - best[v]) / best[v];
        max_rel = std::max(max_rel, r);
        mean_rel += r / n;
      }
      if (second[v] - best[v] > margin) {
        ++deep;
        deep_equal += multi[v] == best[v];
        EXPECT_LE(multi[v] - best[v], 1e-9 * best[v]) << "vertex " << v;
      }
    }
    std::printf(
        "%s, %zu sources: multi == min of singles (bitwise) at %d of %d vertices (%d of %d "
        "away from the bisectors); above it by at most %.3f %%, mean %.2e\n",
        c.name, c.sources.size(), equal, n, deep_equal, deep, 100 * max_rel, mean_rel);
    EXPECT_LT(max_rel, 0.02);
    EXPECT_LT(mean_rel, 1e-4);
    for (int s : c.sources) EXPECT_EQ(multi[s], 0.0);
  }
  // Against the truth on the sphere: the distance to the nearest of the sources.
  const TriangleMesh sphere = shapes::icosphere(5);
  const std::vector<int> sources = {0, 3000, 7000};
  const std::vector<double> d = FastMarchingSolver(sphere).distances(sources);
  const ErrorStats e = relative_error(
      d, sphere.vertex_count(),
      [&](int v) {
        double best = kInf;
        for (int s : sources)
          best = std::min(best, std::acos(std::clamp(dot(sphere.positions[v], sphere.positions[s]),
                                                     -1.0, 1.0)));
        return best;
      },
      1e-6);
  std::printf(
      "icosphere(5), 3 sources, against great circles: mean relative error %.4f %%, "
      "max %.3f %%\n",
      100 * e.mean, 100 * e.max);
  EXPECT_LT(e.mean, 0.01);
}

TEST(fast_marching, InvariantToRenumbering) {
  for (const TriangleMesh& mesh : {shapes::body_with_limbs(4, 12), shapes::genus_surface(2, 10)}) {
    const unsigned seed = 77;
    const TriangleMesh shuffled = shapes::renumbered(mesh, seed);
    const std::vector<int> perm = shapes::renumbering_permutation(mesh.vertex_count(), seed);
    const FastMarchingSolver a(mesh), b(shuffled);
    const std::vector<int> sources = {3, 1234};
    for (int k = 0; k < 2; ++k) {
      std::vector<int> src = k == 0 ? std::vector<int>{sources[0]} : sources;
      std::vector<int> src_b;
      for (int s : src) src_b.push_back(perm[s]);
      const std::vector<double> da = a.distances(src), db = b.distances(src_b);
      double worst = 0;
      for (int v = 0; v < mesh.vertex_count(); ++v)
        worst = std::max(worst, std::abs(da[v] - db[perm[v]]) / std::max(da[v], 1e-300));
      EXPECT_LT(worst, 1e-9);
    }
  }
}

TEST(fast_marching, ScalesAndMovesWithTheMesh) {
  const TriangleMesh mesh = shapes::body_with_limbs(3, 12);
  const FastMarchingSolver base(mesh);
  const std::vector<double> d = from(base, 17);
  // Edge lengths are stored in single precision, so agreement is to about 1e-7, not 1e-15.
  const auto identity = shapes::rotation_matrix({0, 0, 1}, 0);
  for (double scale : {100.0, 0.01}) {
    const FastMarchingSolver scaled(shapes::transformed(mesh, identity, {}, scale));
    const std::vector<double> ds = from(scaled, 17);
    double worst = 0;
    for (int v = 0; v < mesh.vertex_count(); ++v)
      if (d[v] > 0) worst = std::max(worst, std::abs(ds[v] / scale - d[v]) / d[v]);
    EXPECT_LT(worst, 1e-5) << "scale " << scale;
  }
  const FastMarchingSolver moved(
      shapes::transformed(mesh, shapes::rotation_matrix({1, -2, 0.5}, 2.0), {10, 20, -5}, 1.0));
  const std::vector<double> dm = from(moved, 17);
  double worst = 0;
  for (int v = 0; v < mesh.vertex_count(); ++v)
    if (d[v] > 0) worst = std::max(worst, std::abs(dm[v] - d[v]) / d[v]);
  EXPECT_LT(worst, 1e-5);
}

TEST(fast_marching, MaxDistanceStopsEarly) {
  const TriangleMesh mesh = shapes::genus_surface(3, 10);
  const FastMarchingSolver solver(mesh);
  const std::vector<double> full = from(solver, 42);
  const double range = *std::max_element(full.begin(), full.end());
  for (double fraction : {0.0, 0.05, 0.3, 0.9}) {
    const double limit = fraction * range;
    std::vector<double> part(3, 7.0);  // resized and overwritten
    const int source = 42;
    solver.distances(std::span<const int>(&source, 1), part, limit);
    ASSERT_EQ(part.size(), full.size());
    int within = 0;
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      if (full[v] <= limit) {
        EXPECT_EQ(part[v], full[v]) << "vertex " << v;
        ++within;
      } else {
        EXPECT_EQ(part[v], kInf) << "vertex " << v;
      }
    }
    EXPECT_GE(within, 1);
  }
  // Multi-source too.
  const std::vector<int> sources = {42, 4000};
  const std::vector<double> full2 = solver.distances(sources);
  const std::vector<double> part2 = solver.distances(sources, 0.25 * range);
  for (int v = 0; v < mesh.vertex_count(); ++v)
    EXPECT_EQ(part2[v], full2[v] <= 0.25 * range ? full2[v] : kInf);
}

TEST(fast_marching, OpenAndDisconnectedMeshes) {
  // Two spheres far apart: the second one is never reached.
  const TriangleMesh a = shapes::icosphere(3);
  TriangleMesh both = a;
  for (const Vec3& p : a.positions) both.positions.push_back(p + Vec3{10, 0, 0});
  for (const Triangle& t : a.triangles)
    both.triangles.push_back(
        {t[0] + a.vertex_count(), t[1] + a.vertex_count(), t[2] + a.vertex_count()});
  // Plus an isolated vertex and a triangle with a bad index, which are ignored.
  both.positions.push_back({0, 5, 0});
  both.triangles.push_back({0, 1, 1'000'000});
  const std::vector<double> d = geodesic_distances(both, std::vector<int>{0});
  const std::vector<double> alone = geodesic_distances(a, std::vector<int>{0});
  ASSERT_EQ(d.size(), both.positions.size());
  for (int v = 0; v < a.vertex_count(); ++v) EXPECT_NEAR(d[v], alone[v], 1e-12 * (1 + alone[v]));
  for (std::size_t v = a.vertex_count(); v < d.size(); ++v) EXPECT_EQ(d[v], kInf);
  // Sources on both components.
  const std::vector<double> d2 = geodesic_distances(both, std::vector<int>{0, a.vertex_count()});
  for (int v = 0; v < a.vertex_count(); ++v) {
    EXPECT_NEAR(d2[v], alone[v], 1e-12 * (1 + alone[v]));
    EXPECT_NEAR(d2[v + a.vertex_count()], alone[v], 1e-12 * (1 + alone[v]));
  }
  EXPECT_EQ(d2.back(), kInf);
}

TEST(fast_marching, DegenerateInputs) {
  const TriangleMesh sphere = shapes::icosphere(2);
  const FastMarchingSolver solver(sphere);
  // No (valid) source: everything unreachable.
  for (const std::vector<int>& sources : {std::vector<int>{}, std::vector<int>{-1, 99999}}) {
    const std::vector<double> d = solver.distances(sources);
    ASSERT_EQ(d.size(), static_cast<std::size_t>(sphere.vertex_count()));
    for (double x : d) EXPECT_EQ(x, kInf);
  }
  // Duplicate sources are one source.
  EXPECT_EQ(solver.distances(std::vector<int>{7, 7, 7}), from(solver, 7));
  // Empty mesh.
  const FastMarchingSolver empty(TriangleMesh{});
  EXPECT_TRUE(empty.distances(std::vector<int>{0}).empty());
  // A mesh with a zero-area triangle (three collinear points glued onto a disk) still works.
  TriangleMesh disk = shapes::flat_disk(6, 6, 1.0);
  const int last = disk.vertex_count() - 1;
  disk.positions.push_back(lerp(disk.positions[last], disk.positions[last - 1], 0.5));
  disk.triangles.push_back({last, disk.vertex_count() - 1, last - 1});
  const FastMarchingSolver degenerate(disk);
  EXPECT_GT(degenerate.stats().degenerate_corners, 0);
  const std::vector<double> d = from(degenerate, 0);
  // The new vertex is reached only along the degenerate triangle's edges: rim + half the chord.
  EXPECT_NEAR(d.back(), 1.0 + std::sin(3.14159265358979 / 36), 0.005);
}

TEST(fast_marching, ConcurrentRunsOnOneSolver) {
  const TriangleMesh mesh = shapes::body_with_limbs(5, 12);
  const FastMarchingSolver solver(mesh);
  std::vector<std::vector<double>> expected;
  for (int s = 0; s < 8; ++s) expected.push_back(from(solver, s * 500));
  std::vector<int> failures(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      std::vector<double> out;  // reused: no allocation after the first run
      for (int round = 0; round < 6; ++round)
        for (int s = 0; s < 8; ++s) {
          const int source = s * 500;
          solver.distances(std::span<const int>(&source, 1), out, round % 2 ? 1.0 : kInf);
          for (int v = 0; v < mesh.vertex_count(); ++v) {
            const double want = round % 2 && expected[s][v] > 1.0 ? kInf : expected[s][v];
            failures[t] += out[v] != want;
          }
        }
    });
  for (std::thread& th : threads) th.join();
  for (int f : failures) EXPECT_EQ(f, 0);
}

TEST(fast_marching, OneOffFunctionMatchesSolver) {
  const TriangleMesh mesh = shapes::limb(90, 32);
  const std::vector<int> sources = {0, mesh.vertex_count() - 1};
  EXPECT_EQ(geodesic_distances(mesh, sources), FastMarchingSolver(mesh).distances(sources));
  // The two ends of the bent limb: about the centreline length plus the radius at each end.
  const std::vector<double> d = geodesic_distances(mesh, std::vector<int>{mesh.vertex_count() - 1});
  const int start_pole = mesh.vertex_count() - 1 - (32 / 4 - 1) * 32 - 1;
  EXPECT_NEAR(mesh.positions[start_pole].x, -0.5, 1e-12);
  EXPECT_GT(d[start_pole], 5.0);
  EXPECT_LT(d[start_pole], 6.0);
}

}  // namespace
}  // namespace reebdex
