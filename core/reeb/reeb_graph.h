// The Reeb graph of f: nodes at critical points, one arc per chart. Built from a ChartPartition,
// simplified by persistence, and checked against the genus (a closed orientable surface of genus
// g has a Reeb graph with exactly g independent loops).
#pragma once

#include <vector>

#include "core/reeb/chart_partition.h"
#include "core/reeb/critical_points.h"

namespace reebdex {

struct ReebNode {
  int vertex = -1;
  double f = 0;
  CriticalKind kind = CriticalKind::saddle;
};

using ReebArc = ChartEnds;  // node ids; lower has the smaller f

struct ReebGraph {
  std::vector<ReebNode> nodes;
  std::vector<ReebArc> arcs;  // arc i is chart i of the partition it was built from

  // Independent cycles: arcs - nodes + connected components.
  int loops() const;
};

ReebGraph reeb_graph(const std::vector<ReebNode>& nodes, const ChartPartition& partition);

// The simplified graph as a merge of the original one: which nodes remain, which new arc each
// original arc (chart) became part of, and the new arcs' ends (original node ids).
struct Simplification {
  std::vector<int> kept_nodes;
  std::vector<int> arc_of;  // original arc -> new arc
  std::vector<ReebArc> arcs;
};

// Cancels leaf branches (an extremum and the saddle it hangs from) whose f-span is below
// `threshold`, smallest first, while the saddle keeps another branch on that side; nodes left
// with one arc up and one down are dropped and their arcs joined. Loops are never cancelled, and
// a branch is kept when cancelling it would join two extrema directly. A cancelled branch joins
// the arc across the saddle's curve with which it shares the longest boundary (`contacts`, from
// the cut the graph was built from), so the result does not depend on vertex numbering.
Simplification simplify_by_persistence(const ReebGraph& graph, double threshold,
                                       const std::vector<ChartContact>& contacts);

}  // namespace reebdex
