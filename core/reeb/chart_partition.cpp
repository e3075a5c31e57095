#include "core/reeb/chart_partition.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <tuple>

#include "core/base/disjoint_sets.h"
#include "core/signatures/level_set_area.h"

namespace reebdex {
namespace {

// Per-triangle facts reused by every step: corner order by f and the value range.
struct TriangleRange {
  std::array<int, 3> sorted;  // corner vertex ids by increasing f
  double low, high;
};

class Partitioner {
 public:
  Partitioner(const TriangleMesh& mesh, const MeshConnectivity& connectivity,
              std::span<const double> f, PartitionDetail detail)
      : mesh_(mesh), conn_(connectivity), f_(f), full_(detail == PartitionDetail::full) {}

  Result<ChartPartition> run(std::span<const int> node_vertices);
  Result<ChartPartition> merge(std::span<const int> node_vertices, const ChartPartition& cut,
                               std::span<const int> chart_of, std::span<const ChartEnds> ends);

 private:
  Result<bool> make_levels(std::span<const int> node_vertices);
  Result<bool> make_pieces();
  void mark_fibre(int level);
  void unite_pieces(DisjointSets& sets) const;
  void label_charts(DisjointSets& sets);
  Result<bool> summarise_charts(const std::vector<char>& kept);
  void count_cells();
  struct EndClaim {
    int node;
    bool from_below;  // the chart lies above the node's curve
    double length;
  };
  Result<bool> resolve_ends(const std::vector<EndClaim>& claims, PartitionChart& chart) const;

  int piece(int t, int slab) const { return out_.piece_offsets[t] + slab - out_.first_level[t]; }
  // Slabs are the open intervals between consecutive levels; slab s lies below level s.
  int slab_above(int v) const { return slab_above_[v]; }  // first slab above vertex v
  int slab_below(int v) const { return slab_below_[v]; }  // last slab below vertex v
  // The slabs an edge (u, w) crosses, [first, last].
  std::pair<int, int> edge_slabs(int u, int w) const {
    return f_[u] < f_[w] ? std::pair{slab_above(u), slab_below(w)}
                         : std::pair{slab_above(w), slab_below(u)};
  }
  double segment_length(int t, double value) const;

  const TriangleMesh& mesh_;
  const MeshConnectivity& conn_;
  std::span<const double> f_;
  bool full_;
  std::vector<TriangleRange> ranges_;
  std::vector<int> node_vertices_;
  std::vector<char> is_extremum_;
  std::vector<int> slab_above_, slab_below_;  // per vertex: levels <= f(v), levels < f(v)
  // For the boundary between pieces k-1 and k of a triangle (indexed by piece k): the node whose
  // singular level curve runs there, or -1 for a regular level curve.
  std::vector<int> fibre_node_;
  ChartPartition out_;
};

// The slab and piece numbers below index arrays: they are only sound for a finite f.
Result<bool> Partitioner::make_levels(std::span<const int> node_vertices) {
  for (std::size_t v = 0; v < f_.size(); ++v)
    if (!std::isfinite(f_[v]))
      return make_error("reeb_graph_inconsistent",
                        "the Morse function is not finite at vertex " + std::to_string(v));
  node_vertices_.assign(node_vertices.begin(), node_vertices.end());
  std::vector<int> order(node_vertices.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return f_[node_vertices[a]] < f_[node_vertices[b]]; });
  for (int node : order) {
    out_.levels.push_back(f_[node_vertices[node]]);
    out_.level_node.push_back(node);
  }
  is_extremum_.assign(node_vertices.size(), 0);
  for (std::size_t node = 0; node < node_vertices.size(); ++node) {
    const int v = node_vertices[node];
    int lower = 0;
    const auto ring = conn_.ring(v);
    for (int w : ring) lower += f_[w] < f_[v];
    is_extremum_[node] = lower == 0 || lower == int(ring.size());
  }
  const auto& levels = out_.levels;
  slab_above_.resize(f_.size());
  slab_below_.resize(f_.size());
  for (std::size_t v = 0; v < f_.size(); ++v) {
    slab_below_[v] = int(std::lower_bound(levels.begin(), levels.end(), f_[v]) - levels.begin());
    const bool on_level = slab_below_[v] < int(levels.size()) && levels[slab_below_[v]] == f_[v];
    slab_above_[v] = slab_below_[v] + on_level;
  }
  return true;
}

// A triangle whose corners share one node's level (f not strictly ordered) would get no piece.
Result<bool> Partitioner::make_pieces() {
  const int nt = mesh_.triangle_count();
  ranges_.resize(nt);
  out_.piece_offsets.assign(nt + 1, 0);
  out_.first_level.resize(nt);
  for (int t = 0; t < nt; ++t) {
    TriangleRange& r = ranges_[t];
    r.sorted = mesh_.triangles[t];
    std::sort(r.sorted.begin(), r.sorted.end(), [&](int a, int b) { return f_[a] < f_[b]; });
    r.low = f_[r.sorted[0]];
    r.high = f_[r.sorted[2]];
    out_.first_level[t] = slab_above(r.sorted[0]);
    const int pieces = slab_below(r.sorted[2]) - out_.first_level[t] + 1;
    if (pieces < 1)
      return make_error("reeb_graph_inconsistent",
                        "triangle " + std::to_string(t) + " has all three corners at one level");
    out_.piece_offsets[t + 1] = out_.piece_offsets[t] + pieces;
  }
  fibre_node_.assign(out_.piece_offsets[nt], -1);
  return true;
}

// Follows the level curve through the node of `level` from triangle to triangle, marking the
// piece boundaries it runs along.
void Partitioner::mark_fibre(int level) {
  const int node = out_.level_node[level];
  const int n = node_vertices_[node];
  const double value = out_.levels[level];
  std::vector<int> stack;
  auto visit = [&](int t) {
    const int k = level - out_.first_level[t] + 1;
    if (k < 1 || k >= out_.piece_count(t)) return;  // level does not cross t's interior
    int& mark = fibre_node_[out_.piece_offsets[t] + k];
    if (mark == node) return;
    mark = node;
    stack.push_back(t);
  };
  for (int t : conn_.triangles_around(n)) visit(t);
  while (!stack.empty()) {
    const int t = stack.back();
    stack.pop_back();
    for (int i = 0; i < 3; ++i) {
      const double a = f_[mesh_.triangles[t][i]], b = f_[mesh_.triangles[t][(i + 1) % 3]];
      if ((a < value && value < b) || (b < value && value < a)) visit(conn_.neighbour(t, i));
    }
  }
}

void Partitioner::unite_pieces(DisjointSets& sets) const {
  const int nt = mesh_.triangle_count();
  for (int t = 0; t < nt; ++t) {
    for (int k = 1; k < out_.piece_count(t); ++k)
      if (fibre_node_[out_.piece_offsets[t] + k] < 0)
        sets.unite(out_.piece_offsets[t] + k - 1, out_.piece_offsets[t] + k);
    for (int i = 0; i < 3; ++i) {
      const int other = conn_.neighbour(t, i);
      if (other < t) continue;
      const auto [first, last] = edge_slabs(mesh_.triangles[t][i], mesh_.triangles[t][(i + 1) % 3]);
      for (int s = first; s <= last; ++s) sets.unite(piece(t, s), piece(other, s));
    }
  }
}

double Partitioner::segment_length(int t, double value) const {
  Vec3 ends[2];
  int found = 0;
  for (int i = 0; i < 3 && found < 2; ++i) {
    const int u = mesh_.triangles[t][i], w = mesh_.triangles[t][(i + 1) % 3];
    const double a = f_[u], b = f_[w];
    if ((a < value && value < b) || (b < value && value < a))
      ends[found++] = lerp(mesh_.positions[u], mesh_.positions[w], (value - a) / (b - a));
    else if (a == value)
      ends[found++] = mesh_.positions[u];
  }
  return found == 2 ? norm(ends[1] - ends[0]) : 0;
}

void Partitioner::label_charts(DisjointSets& sets) {
  const int np = out_.piece_offsets.back();
  std::vector<int> root_chart(np, -1);
  out_.piece_chart.resize(np);
  int charts = 0;
  for (int p = 0; p < np; ++p) {
    int& chart = root_chart[sets.find(p)];
    if (chart < 0) chart = charts++;
    out_.piece_chart[p] = chart;
  }
  out_.charts.assign(charts, {});
}

// Areas and face counts (full detail), the curves between charts with their lengths, and each
// chart's two end nodes. Only nodes in `kept` bound charts (all of them for a first cut).
Result<bool> Partitioner::summarise_charts(const std::vector<char>& kept) {
  std::map<std::tuple<int, int, int>, double> contacts;  // (below, above, node) -> length

  // Which nodes' curves bound each chart, from which side, and how long the curves are.
  std::vector<std::vector<EndClaim>> claims(out_.charts.size());
  auto claim = [&](int chart, int node, bool from_below, double length) {
    for (EndClaim& c : claims[chart])
      if (c.node == node && c.from_below == from_below) {
        c.length += length;
        return;
      }
    claims[chart].push_back({node, from_below, length});
  };
  const int nt = mesh_.triangle_count();
  for (int t = 0; t < nt; ++t) {
    const TriangleRange& r = ranges_[t];
    if (!full_) {
      for (int k = 1; k < out_.piece_count(t); ++k) {
        const int p = out_.piece_offsets[t] + k;
        if (fibre_node_[p] < 0 || out_.piece_chart[p] == out_.piece_chart[p - 1]) continue;
        const double length = segment_length(t, out_.levels[out_.first_level[t] + k - 1]);
        claim(out_.piece_chart[p - 1], fibre_node_[p], false, length);
        claim(out_.piece_chart[p], fibre_node_[p], true, length);
        contacts[{out_.piece_chart[p - 1], out_.piece_chart[p], fibre_node_[p]}] += length;
      }
      continue;
    }
    const double area = triangle_area(mesh_.positions[mesh_.triangles[t][0]],
                                      mesh_.positions[mesh_.triangles[t][1]],
                                      mesh_.positions[mesh_.triangles[t][2]]);
    int previous_chart = -1;
    for (int k = 0; k < out_.piece_count(t); ++k) {
      const int p = out_.piece_offsets[t] + k;
      PartitionChart& c = out_.charts[out_.piece_chart[p]];
      const double lo = out_.piece_low(t, k, r.low), hi = out_.piece_high(t, k, r.high);
      const double fa = f_[r.sorted[0]], fb = f_[r.sorted[1]], fc = f_[r.sorted[2]];
      c.area += area_below(fa, fb, fc, area, hi) - area_below(fa, fb, fc, area, lo);
      if (out_.piece_chart[p] != previous_chart) ++c.face_count;
      if (k > 0 && fibre_node_[p] >= 0 && out_.piece_chart[p] != out_.piece_chart[p - 1]) {
        const double length = segment_length(t, lo);
        claim(out_.piece_chart[p - 1], fibre_node_[p], false, length);  // chart below the curve
        claim(out_.piece_chart[p], fibre_node_[p], true, length);
        contacts[{out_.piece_chart[p - 1], out_.piece_chart[p], fibre_node_[p]}] += length;
      }
      previous_chart = out_.piece_chart[p];
    }
  }
  for (std::size_t node = 0; node < node_vertices_.size(); ++node) {
    if (!is_extremum_[node] || !kept[node]) continue;
    const int v = node_vertices_[node];
    for (int t : conn_.triangles_around(v)) {
      const bool is_min = ranges_[t].sorted[0] == v;
      const int p = is_min ? out_.piece_offsets[t] : out_.piece_offsets[t + 1] - 1;
      claim(out_.piece_chart[p], int(node), is_min, 0);
    }
  }
  for (std::size_t chart = 0; chart < out_.charts.size(); ++chart) {
    auto ends = resolve_ends(claims[chart], out_.charts[chart]);
    if (!ends) return ends.error();
  }
  out_.contacts.clear();
  for (const auto& [key, length] : contacts)
    out_.contacts.push_back({std::get<0>(key), std::get<1>(key), std::get<2>(key), length});
  return true;
}

// A chart of a cut lies above its lower node and below its upper one: the lowest node seen from
// above and the highest seen from below. Merged charts come with their ends (the simplified
// graph's arcs): a cancelled branch glued on can make a chart touch its upper node's curve from
// above, beside another chart, so sides prove nothing there. Either way every curve bounding the
// chart must belong to one of its two ends, and its length counts towards that end.
Result<bool> Partitioner::resolve_ends(const std::vector<EndClaim>& claims,
                                       PartitionChart& chart) const {
  auto level = [&](int node) { return f_[node_vertices_[node]]; };
  const bool ends_given = chart.lower_node >= 0 && chart.upper_node >= 0;
  for (const EndClaim& c : claims) {
    if (ends_given) break;
    int& end = c.from_below ? chart.lower_node : chart.upper_node;
    if (end < 0 || (c.from_below ? level(c.node) < level(end) : level(c.node) > level(end)))
      end = c.node;
  }
  if (chart.lower_node < 0 || chart.upper_node < 0 || chart.lower_node == chart.upper_node)
    return make_error("reeb_graph_inconsistent", "a chart is not bounded by a node on both sides");
  for (const EndClaim& c : claims) {
    if (c.node == chart.lower_node)
      chart.lower_perimeter += c.length;
    else if (c.node == chart.upper_node)
      chart.upper_perimeter += c.length;
    else
      return make_error("reeb_graph_inconsistent",
                        "a chart is bounded by two different nodes on one side");
  }
  return true;
}

// Euler characteristic of each open chart: its cells (pieces, edge pieces, level segments, mesh
// vertices and cut points) whose incident pieces all lie in it, counted +1 / -1 / +1.
void Partitioner::count_cells() {
  const auto& chart = out_.piece_chart;
  auto add = [&](int c, int delta) { out_.charts[c].euler_characteristic += delta; };
  const int nt = mesh_.triangle_count();
  for (int t = 0; t < nt; ++t) {
    for (int k = 0; k < out_.piece_count(t); ++k) {
      const int p = out_.piece_offsets[t] + k;
      add(chart[p], +1);
      if (k > 0 && chart[p] == chart[p - 1]) add(chart[p], -1);
    }
    for (int i = 0; i < 3; ++i) {
      const int other = conn_.neighbour(t, i);
      if (other < t) continue;
      const auto [first, last] = edge_slabs(mesh_.triangles[t][i], mesh_.triangles[t][(i + 1) % 3]);
      for (int s = first; s <= last; ++s) {
        add(chart[piece(t, s)], -1);  // the edge's piece in slab s; both sides share its chart
        if (s == last) break;
        const int c = chart[piece(t, s)];
        if (c == chart[piece(t, s + 1)] && c == chart[piece(other, s)] &&
            c == chart[piece(other, s + 1)])
          add(c, +1);  // the cut point at level s lies inside one chart
      }
    }
  }
  for (int v = 0; v < mesh_.vertex_count(); ++v) {
    int c = -2;
    auto meet = [&](int p) { c = c == -2 ? chart[p] : (c == chart[p] ? c : -1); };
    const int s = slab_above(v);
    const bool on_level = s != slab_below(v);
    for (int t : conn_.triangles_around(v)) {
      if (f_[v] == ranges_[t].low) {
        meet(out_.piece_offsets[t]);
      } else if (f_[v] == ranges_[t].high) {
        meet(out_.piece_offsets[t + 1] - 1);
      } else {
        meet(piece(t, s));
        if (on_level) meet(piece(t, s - 1));
      }
    }
    if (c >= 0) add(c, +1);
  }
}

Result<ChartPartition> Partitioner::run(std::span<const int> node_vertices) {
  if (auto ok = make_levels(node_vertices); !ok) return ok.error();
  if (auto ok = make_pieces(); !ok) return ok.error();
  for (int level = 0; level < int(out_.levels.size()); ++level) mark_fibre(level);
  DisjointSets sets(out_.piece_offsets.back());
  unite_pieces(sets);
  label_charts(sets);
  auto ok = summarise_charts(std::vector<char>(node_vertices.size(), 1));
  if (!ok) return ok.error();
  if (full_) count_cells();
  out_.boundary_node = fibre_node_;
  return std::move(out_);
}

Result<ChartPartition> Partitioner::merge(std::span<const int> node_vertices,
                                          const ChartPartition& cut, std::span<const int> chart_of,
                                          std::span<const ChartEnds> ends) {
  if (auto ok = make_levels(node_vertices); !ok) return ok.error();
  if (auto ok = make_pieces(); !ok) return ok.error();
  fibre_node_ = cut.boundary_node;
  int charts = 0;
  out_.piece_chart.resize(cut.piece_chart.size());
  for (std::size_t p = 0; p < cut.piece_chart.size(); ++p) {
    out_.piece_chart[p] = chart_of[cut.piece_chart[p]];
    charts = std::max(charts, out_.piece_chart[p] + 1);
  }
  out_.charts.assign(std::max<std::size_t>(charts, ends.size()), {});
  std::vector<char> kept(node_vertices.size(), 0);
  for (std::size_t c = 0; c < ends.size(); ++c) {
    out_.charts[c].lower_node = ends[c].lower;
    out_.charts[c].upper_node = ends[c].upper;
    kept[ends[c].lower] = kept[ends[c].upper] = 1;
  }
  auto ok = summarise_charts(kept);
  if (!ok) return ok.error();
  count_cells();
  out_.boundary_node = fibre_node_;
  return std::move(out_);
}

}  // namespace

Result<ChartPartition> partition_into_charts(const TriangleMesh& mesh,
                                             const MeshConnectivity& connectivity,
                                             std::span<const double> f,
                                             std::span<const int> node_vertices,
                                             PartitionDetail detail) {
  return Partitioner(mesh, connectivity, f, detail).run(node_vertices);
}

Result<ChartPartition> merge_charts(const TriangleMesh& mesh, const MeshConnectivity& connectivity,
                                    std::span<const double> f, std::span<const int> node_vertices,
                                    const ChartPartition& cut, std::span<const int> chart_of,
                                    std::span<const ChartEnds> ends) {
  return Partitioner(mesh, connectivity, f, PartitionDetail::full)
      .merge(node_vertices, cut, chart_of, ends);
}

}  // namespace reebdex
