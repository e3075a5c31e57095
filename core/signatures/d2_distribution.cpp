#include "core/signatures/d2_distribution.h"

#include <cmath>
#include <cstddef>
#include <vector>

namespace reebdex {
namespace {

// splitmix64 (Steele, Lea, Flood 2014), used only to expand the seed into xoshiro's state.
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// xoshiro256** 1.0 (Blackman and Vigna 2018).
class Xoshiro256 {
 public:
  explicit Xoshiro256(std::uint64_t seed) {
    for (std::uint64_t& word : s_) word = splitmix64(seed);
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::array<std::uint64_t, 4> s_{};
};

// A triangle as its first corner and two edge vectors, so that sampling reads one record.
struct SampledTriangle {
  Vec3 origin, edge1, edge2;
};

// Area-weighted triangle choice: the first triangle whose cumulative area exceeds x = u * total,
// the answer of a binary search in the cumulative table. A guide table (Chen and Asau 1974) makes
// it O(1) on most meshes: bucket b of width total / (2n) holds the x in [b, b + 1) * total / (2n)
// and guide_[b] is the answer at its left end, so two branch-free steps forward from it usually
// reach the answer. The result is checked, and a branch-free binary search over the whole table
// is the fallback (for buckets that hold more than two triangle ends, or should rounding put x
// outside its bucket), so the choice is exactly that of the plain binary search.
class SurfaceSampler {
 public:
  explicit SurfaceSampler(const TriangleMesh& mesh) {
    triangles_.reserve(mesh.triangles.size());
    cumulative_.reserve(mesh.triangles.size());
    double total = 0;
    for (const Triangle& t : mesh.triangles) {
      const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
      const double area = triangle_area(a, b, c);
      if (!(area > 0)) continue;  // never chosen (also drops NaN areas)
      total += area;
      triangles_.push_back({a, b - a, c - a});
      cumulative_.push_back(total);
    }
    total_ = total;
    if (!valid()) return;

    const std::size_t n = cumulative_.size(), buckets = 2 * n;
    buckets_per_area_ = static_cast<double>(buckets) / total_;
    guide_.resize(buckets);
    std::size_t i = 0;
    for (std::size_t b = 0; b < buckets; ++b) {
      const double left = static_cast<double>(b) / buckets_per_area_;
      while (i + 1 < n && cumulative_[i] <= left) ++i;
      guide_[b] = static_cast<std::uint32_t>(i);
    }
  }

  // (The guide stores 32-bit indices; 2^31 triangles would need over 100 GB anyway.)
  bool valid() const {
    return !triangles_.empty() && std::isfinite(total_) && total_ > 0 &&
           triangles_.size() < std::size_t{1} << 31;
  }

  // Osada et al.'s formula: with r1, r2 uniform in [0, 1),
  // p = (1 - sqrt(r1)) a + sqrt(r1) (1 - r2) b + sqrt(r1) r2 c is uniform on triangle abc.
  Vec3 sample(Xoshiro256& rng) const {
    const SampledTriangle& t = triangles_[choose(rng.uniform() * total_)];
    const double s = std::sqrt(rng.uniform()), r2 = rng.uniform();
    return t.origin + t.edge1 * (s * (1 - r2)) + t.edge2 * (s * r2);
  }

 private:
  // The triangle for x in [0, total): the first whose cumulative area exceeds x, or the last one
  // in case rounding puts x at the total.
  std::size_t choose(double x) const {
    const double* cum = cumulative_.data();
    const std::size_t n = cumulative_.size();
    const std::size_t last = guide_.size() - 1;
    const double bucket = x * buckets_per_area_;  // inf or NaN if the total area is subnormal
    std::size_t i =
        guide_[bucket < static_cast<double>(last) ? static_cast<std::size_t>(bucket) : last];
    i += static_cast<std::size_t>(i + 1 < n && cum[i] <= x);
    i += static_cast<std::size_t>(i + 1 < n && cum[i] <= x);
    const bool above_previous = i == 0 || cum[i - 1] <= x;
    const bool below_own = cum[i] > x || i + 1 == n;
    return above_previous && below_own ? i : binary_search(x);
  }

  std::size_t binary_search(double x) const {
    const double* base = cumulative_.data();
    std::size_t n = cumulative_.size();
    while (n > 1) {  // the answer stays in [base, base + n]
      const std::size_t half = n / 2;
      base = base[half - 1] <= x ? base + half : base;
      n -= half;
    }
    const std::size_t i = static_cast<std::size_t>(base - cumulative_.data());
    return *base <= x && i + 1 < cumulative_.size() ? i + 1 : i;
  }

  std::vector<SampledTriangle> triangles_;
  std::vector<double> cumulative_;
  std::vector<std::uint32_t> guide_;
  double total_ = 0;
  double buckets_per_area_ = 0;
};

}  // namespace

D2Histogram d2_distribution(const TriangleMesh& mesh, const D2Options& options) {
  D2Histogram histogram{};
  if (options.point_pairs <= 0) return histogram;
  const SurfaceSampler sampler(mesh);
  if (!sampler.valid()) return histogram;

  Xoshiro256 rng(options.seed);
  const int pairs = options.point_pairs;
  std::vector<double> distances(static_cast<std::size_t>(pairs));
  double sum = 0;
  for (double& d : distances) {
    const Vec3 p = sampler.sample(rng);
    const Vec3 q = sampler.sample(rng);
    d = norm(p - q);
    sum += d;
  }
  const double mean = sum / pairs;
  if (!(mean > 0) || !std::isfinite(mean)) return histogram;

  constexpr double kRange = 3.0;
  const double to_bin = kD2Bins / (kRange * mean);
  std::array<std::uint32_t, kD2Bins> counts{};
  for (const double d : distances) {
    const double x = d * to_bin;
    ++counts[x < kD2Bins ? static_cast<int>(x) : kD2Bins - 1];
  }
  for (int k = 0; k < kD2Bins; ++k)
    histogram[k] = static_cast<float>(static_cast<double>(counts[k]) / pairs);
  return histogram;
}

double d2_distance(std::span<const float, kD2Bins> a, std::span<const float, kD2Bins> b) {
  double l1 = 0;
  for (int k = 0; k < kD2Bins; ++k) l1 += std::fabs(static_cast<double>(a[k]) - b[k]);
  return l1;
}

}  // namespace reebdex
