// The cut of a surface into Reeb charts: the connected components of the surface minus the
// level-set components through the Reeb graph's nodes. Each triangle is split along the node
// levels that cross it into "pieces" (the part of the triangle between two consecutive levels),
// so chart boundaries are exact level curves. Knows nothing of signatures or files.
#pragma once

#include <span>
#include <vector>

#include "core/mesh.h"
#include "core/mesh_connectivity.h"
#include "core/result.h"

namespace reebdex {

struct PartitionChart {
  int lower_node = -1;  // node whose level curve bounds the chart from below (or the minimum)
  int upper_node = -1;
  double area = 0;
  double lower_perimeter = 0;  // length of the boundary curve at lower_node (0 at an extremum)
  double upper_perimeter = 0;
  int euler_characteristic = 0;  // of the open chart (compactly supported): disk 1, annulus 0
  int face_count = 0;            // triangles with a piece in the chart
  double f_min = 0, f_max = 0;
};

struct ChartPartition {
  std::vector<double> levels;      // node values, increasing
  std::vector<int> level_node;     // node index of each level
  std::vector<int> piece_offsets;  // pieces of triangle t: [piece_offsets[t], piece_offsets[t+1])
  std::vector<int> first_level;    // per triangle: index of the first level above its minimum
  std::vector<int> piece_chart;    // chart of every piece
  std::vector<PartitionChart> charts;

  int piece_count(int t) const { return piece_offsets[t + 1] - piece_offsets[t]; }
  // Value range [lo, hi] of piece k of triangle t, given the triangle's own range.
  double piece_low(int t, int k, double triangle_low) const {
    return k == 0 ? triangle_low : levels[first_level[t] + k - 1];
  }
  double piece_high(int t, int k, double triangle_high) const {
    return k == piece_count(t) - 1 ? triangle_high : levels[first_level[t] + k];
  }
};

// How much to compute: `graph` gives the charts' end nodes only (enough for the Reeb graph);
// `full` adds areas, perimeters, face counts and Euler characteristics.
enum class PartitionDetail { graph, full };

// Cuts the surface at the level curves through node_vertices (f strictly ordered). A region cut
// off by a node that keeps only some of its branches (a branch cancelled by persistence) is
// glued to the chart across its boundary, so every chart ends at exactly one node on each side.
Result<ChartPartition> partition_into_charts(const TriangleMesh& mesh,
                                             const MeshConnectivity& connectivity,
                                             std::span<const double> f,
                                             std::span<const int> node_vertices,
                                             PartitionDetail detail = PartitionDetail::full);

}  // namespace reebdex
