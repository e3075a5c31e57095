// The Reeb graph of f: nodes at critical points, one arc per chart. Built from a ChartPartition,
// simplified by persistence, and checked against the genus (a closed orientable surface of genus
// g has a Reeb graph with exactly g independent loops).
#pragma once

#include <vector>

#include "core/chart_partition.h"
#include "core/critical_points.h"

namespace reebdex {

struct ReebNode {
  int vertex = -1;
  double f = 0;
  CriticalKind kind = CriticalKind::saddle;
};

struct ReebArc {
  int lower = -1;  // node ids; lower has the smaller f
  int upper = -1;
};

struct ReebGraph {
  std::vector<ReebNode> nodes;
  std::vector<ReebArc> arcs;  // arc i is chart i of the partition it was built from

  // Independent cycles: arcs - nodes + connected components.
  int loops() const;
};

ReebGraph reeb_graph(const std::vector<ReebNode>& nodes, const ChartPartition& partition);

// Cancels leaf branches (an extremum and the saddle it hangs from) whose f-span is below
// `threshold`, smallest first, while the saddle keeps another branch on that side; nodes left
// with one arc up and one down are dropped. Loops are never cancelled, and a branch is kept when
// cancelling it would join two extrema directly. Returns the ids of the nodes that remain.
std::vector<int> persistent_nodes(const ReebGraph& graph, double threshold);

}  // namespace reebdex
