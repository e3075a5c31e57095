#include "core/reeb/reeb_graph.h"

#include <cmath>
#include <limits>

#include "core/base/disjoint_sets.h"

namespace reebdex {

int ReebGraph::loops() const {
  DisjointSets sets(int(nodes.size()));
  int components = int(nodes.size());
  for (const ReebArc& a : arcs) components -= sets.unite(a.lower, a.upper);
  return int(arcs.size()) - int(nodes.size()) + components;
}

ReebGraph reeb_graph(const std::vector<ReebNode>& nodes, const ChartPartition& partition) {
  ReebGraph graph;
  graph.nodes = nodes;
  for (const PartitionChart& c : partition.charts)
    graph.arcs.push_back({c.lower_node, c.upper_node});
  return graph;
}

namespace {

// Mutable view of the graph for simplification, with the arcs above and below every node.
struct WorkingGraph {
  explicit WorkingGraph(const ReebGraph& g)
      : nodes(g.nodes),
        arcs(g.arcs),
        up(g.nodes.size()),
        down(g.nodes.size()),
        regions(int(g.arcs.size())) {
    node_alive.assign(nodes.size(), 1);
    representative.resize(arcs.size());
    for (int a = 0; a < int(arcs.size()); ++a) representative[a] = a;
    for (int a = 0; a < int(arcs.size()); ++a) {
      up[arcs[a].lower].push_back(a);
      down[arcs[a].upper].push_back(a);
    }
  }
  const std::vector<int>& arcs_of(int node, bool upward) const {
    return upward ? up[node] : down[node];
  }
  bool is_extremum(int node) const { return nodes[node].kind != CriticalKind::saddle; }

  void remove_arc(int arc) {
    erase(up[arcs[arc].lower], arc);
    erase(down[arcs[arc].upper], arc);
  }

  // A node with one arc up and one down is no longer critical in the graph: merge its arcs.
  void drop_if_regular(int node) {
    if (down[node].size() != 1 || up[node].size() != 1 || is_extremum(node)) return;
    const int below = down[node][0], above = up[node][0];
    const int top = arcs[above].upper;
    remove_arc(above);
    erase(down[node], below);
    arcs[below].upper = top;
    down[top].push_back(below);
    node_alive[node] = 0;
    regions.unite(below, above);
    keep_representative(below);
  }

  // The working arc id stays the id under which the region set is found.
  void keep_representative(int arc) { representative[regions.find(arc)] = arc; }
  int arc_of_region(int original_arc) { return representative[regions.find(original_arc)]; }

  std::vector<ReebNode> nodes;
  std::vector<ReebArc> arcs;
  std::vector<std::vector<int>> up, down;
  std::vector<char> node_alive;
  DisjointSets regions;             // original arcs (charts) merged so far
  std::vector<int> representative;  // region root -> the working arc that holds it

 private:
  static void erase(std::vector<int>& v, int x) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i] == x) {
        v.erase(v.begin() + i);
        return;
      }
  }
};

struct Cancellation {
  int leaf = -1, arc = -1, saddle = -1;
  double span = std::numeric_limits<double>::infinity();
};

// The cheapest leaf branch that may be cancelled, or leaf == -1.
Cancellation cheapest_branch(const WorkingGraph& g, double threshold) {
  Cancellation best;
  for (int leaf = 0; leaf < int(g.nodes.size()); ++leaf) {
    if (!g.node_alive[leaf] || !g.is_extremum(leaf)) continue;
    const bool is_max = g.nodes[leaf].kind == CriticalKind::maximum;
    const auto& arcs = g.arcs_of(leaf, !is_max);
    if (arcs.size() != 1 || !g.arcs_of(leaf, is_max).empty()) continue;
    const ReebArc& arc = g.arcs[arcs[0]];
    const int saddle = is_max ? arc.lower : arc.upper;
    if (g.is_extremum(saddle)) continue;
    const auto& same_side = g.arcs_of(saddle, is_max);
    const auto& other_side = g.arcs_of(saddle, !is_max);
    if (same_side.size() < 2) continue;  // the saddle would become an extremum
    if (same_side.size() == 2 && other_side.size() == 1) {
      // The saddle becomes regular and its two remaining arcs join: refuse to join two extrema.
      const int kept = same_side[0] == arcs[0] ? same_side[1] : same_side[0];
      const int far_a = is_max ? g.arcs[kept].upper : g.arcs[kept].lower;
      const int far_b = is_max ? g.arcs[other_side[0]].lower : g.arcs[other_side[0]].upper;
      if (g.is_extremum(far_a) && g.is_extremum(far_b)) continue;
    }
    const double span = std::abs(g.nodes[leaf].f - g.nodes[saddle].f);
    if (span < threshold && span < best.span) best = {leaf, arcs[0], saddle, span};
  }
  return best;
}

// The arc across `saddle`'s curve from the cancelled branch `arc` (on the other side) that
// shares the longest boundary with it; ties go to the smaller arc id.
int glue_target(WorkingGraph& g, int arc, int saddle, bool branch_is_above,
                const std::vector<ChartContact>& contacts) {
  const std::vector<int>& candidates = g.arcs_of(saddle, !branch_is_above);
  std::vector<double> shared(candidates.size(), 0);
  for (const ChartContact& c : contacts) {
    const int branch_side = branch_is_above ? c.above : c.below;
    const int other_side = branch_is_above ? c.below : c.above;
    if (g.arc_of_region(branch_side) != arc) continue;
    for (std::size_t i = 0; i < candidates.size(); ++i)
      if (g.arc_of_region(other_side) == candidates[i]) shared[i] += c.length;
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < candidates.size(); ++i)
    if (shared[i] > shared[best] || (shared[i] == shared[best] && candidates[i] < candidates[best]))
      best = i;
  return candidates[best];
}

}  // namespace

Simplification simplify_by_persistence(const ReebGraph& graph, double threshold,
                                       const std::vector<ChartContact>& contacts) {
  WorkingGraph g(graph);
  for (int node = 0; node < int(g.nodes.size()); ++node) g.drop_if_regular(node);
  for (;;) {
    const Cancellation c = cheapest_branch(g, threshold);
    if (c.leaf < 0) break;
    const bool above = g.nodes[c.leaf].kind == CriticalKind::maximum;
    g.node_alive[c.leaf] = 0;
    g.remove_arc(c.arc);
    // Glue the branch's region across the saddle's curve, then let the saddle go if it became
    // regular (its two remaining arcs join, taking the branch along).
    const int target = glue_target(g, c.arc, c.saddle, above, contacts);
    g.regions.unite(target, c.arc);
    g.keep_representative(target);
    g.drop_if_regular(c.saddle);
  }
  Simplification out;
  for (int node = 0; node < int(g.nodes.size()); ++node)
    if (g.node_alive[node]) out.kept_nodes.push_back(node);
  std::vector<int> new_id(g.arcs.size(), -1);
  for (int a = 0; a < int(g.arcs.size()); ++a) {
    const int arc = g.arc_of_region(a);
    if (new_id[arc] < 0) {
      new_id[arc] = int(out.arcs.size());
      out.arcs.push_back(g.arcs[arc]);
    }
    out.arc_of.push_back(new_id[arc]);
  }
  return out;
}

}  // namespace reebdex
