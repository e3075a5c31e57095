// The cut of a surface into Reeb charts: the connected components of the surface minus the
// level-set components through the Reeb graph's nodes. Each triangle is split along the node
// levels that cross it into "pieces" (the part of the triangle between two consecutive levels),
// so chart boundaries are exact level curves. Knows nothing of signatures or files.
#pragma once

#include <span>
#include <vector>

#include "core/base/result.h"
#include "core/mesh/mesh.h"
#include "core/mesh/mesh_connectivity.h"

namespace reebdex {

struct PartitionChart {
  int lower_node = -1;  // node whose level curve bounds the chart from below (or the minimum)
  int upper_node = -1;
  double area = 0;
  double lower_perimeter = 0;  // length of the boundary curve at lower_node (0 at an extremum)
  double upper_perimeter = 0;
  int euler_characteristic = 0;  // of the open chart (compactly supported): disk 1, annulus 0
  int face_count = 0;            // triangles with a piece in the chart
};

// The nodes a chart runs between (node indices), lower first.
struct ChartEnds {
  int lower = -1, upper = -1;
};

// A stretch of a node's level curve with one chart below it and another above.
struct ChartContact {
  int below = -1, above = -1, node = -1;
  double length = 0;
};

struct ChartPartition {
  std::vector<double> levels;      // node values, increasing
  std::vector<int> level_node;     // node index of each level
  std::vector<int> piece_offsets;  // pieces of triangle t: [piece_offsets[t], piece_offsets[t+1])
  std::vector<int> first_level;    // per triangle: index of the first level above its minimum
  std::vector<int> piece_chart;    // chart of every piece
  // Per piece k >= 1 of a triangle: the node whose level curve separates it from piece k-1, or
  // -1 for a regular level curve.
  std::vector<int> boundary_node;
  std::vector<PartitionChart> charts;
  std::vector<ChartContact> contacts;  // between different charts, summed per (below, above, node)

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

// Cuts the surface at the level curves through node_vertices (f strictly ordered): every chart
// ends at exactly one node on each side, or the cut fails with "reeb_graph_inconsistent".
Result<ChartPartition> partition_into_charts(const TriangleMesh& mesh,
                                             const MeshConnectivity& connectivity,
                                             std::span<const double> f,
                                             std::span<const int> node_vertices,
                                             PartitionDetail detail = PartitionDetail::full);

// The charts of a coarser Reeb graph as unions of a cut's charts: chart c of `cut` becomes chart
// chart_of[c], which runs between ends[chart_of[c]]. Computes every measure of the result, and
// fails if a merged chart is bounded by a curve of any other node.
Result<ChartPartition> merge_charts(const TriangleMesh& mesh, const MeshConnectivity& connectivity,
                                    std::span<const double> f, std::span<const int> node_vertices,
                                    const ChartPartition& cut, std::span<const int> chart_of,
                                    std::span<const ChartEnds> ends);

}  // namespace reebdex
