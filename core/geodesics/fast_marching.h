// Geodesic distances on triangle meshes by fast marching (Kimmel & Sethian 1998, "Computing
// geodesic paths on manifolds"): Dijkstra's ordering (binary heap, lazy deletion), each vertex
// updated from the triangles around it by planar unfolding, and obtuse angles split by a virtual
// edge to a vertex found by unfolding the neighbouring triangles (so every update triangle is
// acute at the vertex being updated). A plain function for one-off use, beside a solver object
// that keeps the per-mesh precomputation for repeated runs (as geometry-central's
// heatMethodDistance and HeatMethodDistanceSolver).
//
// The triangle update: the target C and its two accepted supports A, B are laid out in the plane;
// first the point-source solution (the virtual source S at distances T_A from A and T_B from B,
// beyond the edge AB; T_C = |S - C| if S lies inside the angle at C), which is exact for a planar
// point source; if there is no such S, the Kimmel-Sethian plane-wave quadratic with its upwind
// (causality) check; and always the Dijkstra edge updates T_A + |AC|, T_B + |BC|. On the
// 10242-vertex unit icosphere the mean relative error against great-circle distances is 0.10-0.15 %
// (the plane-wave update alone gives 0.75-0.96 %, plain Dijkstra about 7 %); planar meshes come
// out exact to about 1e-6 even with every triangle obtuse.
//
// Several sources: one sweep in which each vertex remembers which source's front reached it, and
// a triangle update never combines two fronts. The result is never below the minimum of the
// single-source runs, equal to it (within 1e-9, mostly bit for bit) wherever the nearest source
// is nearer by a few edge lengths, and at most a percent or so above it next to the bisectors.
//
// Works on closed or open (boundary) meshes and on disconnected ones (unreached vertices stay
// +infinity). Triangles with an out-of-range or repeated index are ignored. Results do not depend
// on the vertex or triangle numbering (internally vertices are sorted along a Morton curve, which
// also keeps a sweep's memory accesses local).
#pragma once

#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "core/base/analysis_deadline.h"
#include "core/mesh/mesh.h"

namespace reebdex {

class FastMarchingSolver {
 public:
  // Precomputes, per vertex, the triangle updates it takes part in as a support vertex (edge
  // lengths and angle of the target corner), with obtuse corners replaced by two acute virtual
  // triangles. Copies nothing of the mesh itself. Once the deadline is reached it stops and is
  // left empty (vertex_count() 0): check the deadline before using it.
  explicit FastMarchingSolver(const TriangleMesh& mesh, const AnalysisDeadline& deadline = {});
  // Gives back this thread's scratch space if it was sized for a large mesh, so that a worker
  // thread does not keep tens of megabytes after one large analysis.
  ~FastMarchingSolver();
  FastMarchingSolver(FastMarchingSolver&&) = default;
  FastMarchingSolver& operator=(FastMarchingSolver&&) = default;

  // Distance from the nearest source (out-of-range source indices are ignored). Vertices farther
  // than max_distance are not computed and keep +infinity (early stop); those within are exactly
  // the values of the full run. Once the deadline is reached the run stops where it is (the
  // vertices not reached yet stay +infinity): check the deadline before using the result.
  std::vector<double> distances(std::span<const int> sources, double max_distance = INFINITY,
                                const AnalysisDeadline& deadline = {}) const;
  // The same, writing into `out` (resized to the vertex count), so that repeated calls do not
  // allocate. Concurrent calls on one const solver are safe (the scratch space is per thread).
  void distances(std::span<const int> sources, std::vector<double>& out,
                 double max_distance = INFINITY, const AnalysisDeadline& deadline = {}) const;

  int vertex_count() const { return vertex_count_; }

  // What the precomputation found, for tests and diagnostics.
  struct Stats {
    int obtuse_corners = 0;      // corners with an angle above 90 degrees
    int virtual_edges = 0;       // of those, split by a virtual edge found by unfolding
    int degenerate_corners = 0;  // zero-area triangles' corners (edge updates only)
  };
  const Stats& stats() const { return stats_; }

 private:
  // One triangle update seen from one of its two support vertices ("self"): when self is
  // accepted, target gets self's value + len_self (the edge update) and, if `other` is accepted
  // too, the planar upwind update of the triangle (target, self, other) whose corner at target
  // has sides len_self, len_other and angle acos(cos_angle). other = -1: edge update only.
  // Single precision keeps an update at 20 bytes (the sweep is bound by fetching them); the
  // values themselves are accumulated in double.
  struct Update {
    int target;
    int other;
    float len_self;
    float len_other;
    float cos_angle;
  };

  int vertex_count_ = 0;
  std::vector<int> internal_of_;  // input vertex -> internal (spatially sorted) index
  std::vector<int> original_of_;  // internal index -> input vertex
  std::vector<int> offsets_;      // CSR over support vertices into updates_
  // Not a vector: its resize() would zero hundreds of megabytes (and fault their pages in) in one
  // go that no deadline check can interrupt; these are written once, in a checked loop.
  std::unique_ptr<Update[]> updates_;
  Stats stats_;
};

// One-off geodesic distances from the nearest of `sources` (builds a solver and runs it once).
std::vector<double> geodesic_distances(const TriangleMesh& mesh, std::span<const int> sources);

}  // namespace reebdex
