// The D2 shape distribution of Osada, Funkhouser, Chazelle and Dobkin, "Shape distributions"
// (ACM TOG 2002): the histogram of Euclidean distances between random pairs of points uniformly
// distributed on the surface. It is the global baseline of docs/matching.md (Baselines): invariant
// to rigid motions and (after dividing by the mean distance) to uniform scaling, but NOT pose
// invariant: bending a limb changes the distances between its points and the rest of the surface,
// so the same articulated shape in two poses gets two different histograms (the test
// NotPoseInvariant shows a straight and a bent capsule apart by far more than the sampling noise).
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "core/mesh/mesh.h"

namespace reebdex {

constexpr int kD2Bins = 64;
using D2Histogram = std::array<float, kD2Bins>;

struct D2Options {
  int point_pairs = 1 << 16;
  std::uint64_t seed = 0x5eed;
};

// Distances between `point_pairs` random pairs of points uniformly distributed on the surface
// (triangles chosen with probability proportional to area through a cumulative table and binary
// search, sped up by a guide table that never changes the choice; points by Osada's uniform
// barycentric formula), divided by their mean so the histogram is scale
// invariant, binned over [0, 3) (bin k covers [3k / 64, 3(k + 1) / 64); values >= 3 go to the last
// bin), normalised to sum 1. Deterministic for a given mesh (positions and triangle order) and
// options: the generator is a fixed xoshiro256** seeded by splitmix64, not a standard library
// distribution, so the samples do not depend on the library version (a compiler contracting
// multiply-adds into FMA on another target could still move a rare pair across a bin edge). Works
// on any triangle mesh (open, non-manifold, zero-area triangles are never chosen); indices must be
// in range. A mesh without positive finite area, or point_pairs <= 0, gives the all-zero histogram.
// Sampling noise with the default 65,536 pairs: d2_distance between two independent samplings of
// one surface is about 0.03 (measured up to 0.04). Cost: about 2 ms for a 5,000-vertex mesh.
D2Histogram d2_distribution(const TriangleMesh& mesh, const D2Options& options = {});

// L1 distance between two histograms (0..2 for normalised ones).
double d2_distance(std::span<const float, kD2Bins> a, std::span<const float, kD2Bins> b);

}  // namespace reebdex
