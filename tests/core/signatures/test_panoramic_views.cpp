// The panoramic views (core/signatures/panoramic_views.h), the rigid term: what each block holds,
// a sphere's known answer, invariance to rigid motion, scale and numbering, that any triangles
// will do, and that different shapes are far apart compared with moved copies of one.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <numeric>
#include <string>
#include <thread>

#include "core/signatures/panoramic_views.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

std::vector<float> descriptor(const TriangleMesh& mesh) {
  auto d = panoramic_descriptor(mesh);
  EXPECT_TRUE(d) << d.error().message;
  return d ? *d : std::vector<float>{};
}

// The shape the invariance tests move: a body with limbs has three distinct principal variances.
TriangleMesh asymmetric_shape() {
  return shapes::body_with_limbs(3, 12);
}

// Moved copies differ by the rounding of the rays only: the frame moves with the shape and a flip
// of an axis maps the sample grid onto itself (measured at most 1.6e-7); other shapes are more
// than a thousand times farther apart.
constexpr double kCopyTolerance = 1e-4;

TEST(PanoramicViews, SixBlocksEachSummingToOne) {
  const std::vector<float> d = descriptor(asymmetric_shape());
  ASSERT_EQ(d.size(), panorama_size());
  const std::size_t block = d.size() / 6;
  for (int b = 0; b < 6; ++b) {
    const double sum = std::accumulate(d.begin() + b * block, d.begin() + (b + 1) * block, 0.0);
    EXPECT_NEAR(sum, 1, 1e-5) << "block " << b;
  }
}

// Around any axis through its centre a sphere looks the same at every angle: along the angle
// each map is constant, so every coefficient but the angle's zero frequency vanishes.
TEST(PanoramicViews, ASphereHasNothingButTheAnglesZeroFrequency) {
  const PanoramaOptions options;
  const std::vector<float> d = descriptor(shapes::icosphere(5));
  const int per_row = options.angular_frequencies + 1;
  double zero = 0, other = 0;
  for (std::size_t i = 0; i < d.size(); ++i) (i % per_row == 0 ? zero : other) += d[i];
  EXPECT_GT(zero, 0.97 * 6);
  EXPECT_LT(other, 0.03 * 6);
}

TEST(PanoramicViews, InvariantToRotationTranslationAndScale) {
  const TriangleMesh mesh = asymmetric_shape();
  const std::vector<float> reference = descriptor(mesh);
  for (double angle : {0.4, 1.9, 3.0}) {
    const auto rotation = shapes::rotation_matrix({1, -2, 0.5}, angle);
    for (double scale : {1.0, 0.001, 1000.0}) {
      const std::vector<float> moved =
          descriptor(shapes::transformed(mesh, rotation, {7, -3, 11}, scale));
      EXPECT_LT(panoramic_distance(reference, moved), kCopyTolerance)
          << "angle " << angle << " scale " << scale;
    }
  }
}

TEST(PanoramicViews, InvariantToNumbering) {
  const TriangleMesh mesh = asymmetric_shape();
  EXPECT_LT(panoramic_distance(descriptor(mesh), descriptor(shapes::renumbered(mesh, 3))),
            kCopyTolerance);
}

// Soups, open surfaces and many pieces: rays need no closed manifold. Two spheres side by side
// are neither one sphere nor an open disk.
TEST(PanoramicViews, WorksOnOpenSurfacesAndSeveralPieces) {
  TriangleMesh pair = shapes::icosphere(3);
  const TriangleMesh other = shapes::transformed(
      shapes::icosphere(3), shapes::rotation_matrix({0, 0, 1}, 0), {3, 0, 0}, 1);
  const int offset = pair.vertex_count();
  pair.positions.insert(pair.positions.end(), other.positions.begin(), other.positions.end());
  for (Triangle t : other.triangles)
    pair.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const std::vector<float> two = descriptor(pair), one = descriptor(shapes::icosphere(3)),
                           disk = descriptor(shapes::flat_disk(8, 6, 1.0));
  ASSERT_EQ(two.size(), panorama_size());
  ASSERT_EQ(disk.size(), panorama_size());
  EXPECT_GT(panoramic_distance(two, one), 1000 * kCopyTolerance);
  EXPECT_GT(panoramic_distance(disk, one), 1000 * kCopyTolerance);
}

TEST(PanoramicViews, DifferentShapesAreFarApart) {
  const std::vector<std::vector<float>> shapes = {
      descriptor(shapes::icosphere(4)), descriptor(shapes::uv_torus(48, 16, 1.0, 0.3)),
      descriptor(shapes::cone(1.0, 3.0, 12, 32)), descriptor(asymmetric_shape())};
  for (std::size_t a = 0; a < shapes.size(); ++a)
    for (std::size_t b = a + 1; b < shapes.size(); ++b)
      EXPECT_GT(panoramic_distance(shapes[a], shapes[b]), 1000 * kCopyTolerance) << a << " " << b;
}

// Which principal axis is which is a guess when variances are close: the distance pairs the
// cylinders as best it can, so a descriptor whose cylinders come in another order is at 0.
TEST(PanoramicDistance, PairsTheCylindersInTheBestOrder) {
  const std::vector<float> d = descriptor(asymmetric_shape());
  const std::size_t block = d.size() / 3;
  std::vector<float> shuffled;
  for (int cylinder : {2, 0, 1})
    shuffled.insert(shuffled.end(), d.begin() + cylinder * block,
                    d.begin() + (cylinder + 1) * block);
  EXPECT_EQ(panoramic_distance(d, shuffled), 0);
  EXPECT_GT(panoramic_distance(d, descriptor(shapes::icosphere(3))), 0.1);
  EXPECT_EQ(panoramic_distance(d, std::vector<float>(d.begin(), d.end() - 3)),
            std::numeric_limits<double>::infinity());
}

// Analyses run on several threads at once: FFTW's planner is made thread-safe, and each call
// has its own ray caster, so concurrent descriptors are those of one thread.
TEST(PanoramicViews, ConcurrentCallsGiveTheSameDescriptor) {
  const TriangleMesh mesh = asymmetric_shape();
  const std::vector<float> reference = descriptor(mesh);
  std::vector<std::vector<float>> results(4);
  std::vector<std::thread> threads;
  for (auto& r : results) threads.emplace_back([&r, &mesh] { r = *panoramic_descriptor(mesh); });
  for (auto& t : threads) t.join();
  for (const auto& r : results) EXPECT_EQ(r, reference);
}

// The address space a process has mapped now, from /proc/self/statm (pages).
std::size_t mapped_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  return pages * std::size_t(sysconf(_SC_PAGESIZE));
}

// Embree reports memory it cannot get by null buffers, not by throwing: a ray caster short of
// memory is an out_of_memory error, never a write through a null pointer. In a child process
// whose address space is capped a little above what it has mapped.
TEST(PanoramicViews, AShortageOfMemoryIsAnErrorNotACrash) {
  const TriangleMesh large = shapes::icosphere(7);  // 163,842 vertices: a BVH of tens of MB
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const rlim_t cap = mapped_bytes() + (16u << 20);
    const rlimit limit{cap, cap};
    setrlimit(RLIMIT_AS, &limit);
    const auto d = panoramic_descriptor(large);
    _exit(d ? 2 : d.error().code == "out_of_memory" ? 0 : 3);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child died of signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "2: no shortage met (the cap is too high); 3: another error";
}

TEST(PanoramicViews, RefusesASurfaceWithoutArea) {
  TriangleMesh line;
  line.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  line.triangles = {{0, 1, 2}};
  const auto d = panoramic_descriptor(line);
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error().code, "rigid_descriptor_failed");
}

}  // namespace
}  // namespace reebdex
