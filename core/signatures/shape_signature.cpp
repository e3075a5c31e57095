#include "core/signatures/shape_signature.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "core/cleaning/power_of_two_scale.h"
#include "core/geodesics/fast_marching.h"

namespace reebdex {
namespace {

class StageClock {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

Result<ReebGraph> checked_graph(const std::vector<ReebNode>& nodes, const ChartPartition& partition,
                                int genus) {
  ReebGraph graph = reeb_graph(nodes, partition);
  if (graph.loops() != genus)
    return make_error("reeb_loops_mismatch", "the Reeb graph has " + std::to_string(graph.loops()) +
                                                 " loops but the surface has genus " +
                                                 std::to_string(genus));
  return graph;
}

// The simplified graph with its nodes renumbered 0..k-1, checked against the merged charts (each
// must end where the simplification says) and against the genus; charts get the new node ids.
Result<ReebGraph> simplified_graph(const std::vector<ReebNode>& nodes,
                                   const Simplification& simplified, ChartPartition& partition,
                                   int genus) {
  std::vector<int> new_id(nodes.size(), -1);
  ReebGraph graph;
  for (int node : simplified.kept_nodes) {
    new_id[node] = int(graph.nodes.size());
    graph.nodes.push_back(nodes[node]);
  }
  if (partition.charts.size() != simplified.arcs.size())
    return make_error("reeb_graph_inconsistent",
                      "the merged charts do not match the simplified graph");
  for (std::size_t c = 0; c < partition.charts.size(); ++c) {
    PartitionChart& chart = partition.charts[c];
    if (chart.lower_node != simplified.arcs[c].lower ||
        chart.upper_node != simplified.arcs[c].upper)
      return make_error("reeb_graph_inconsistent",
                        "merged chart " + std::to_string(c) + " does not end where its arc does");
    chart.lower_node = new_id[chart.lower_node];
    chart.upper_node = new_id[chart.upper_node];
    graph.arcs.push_back({chart.lower_node, chart.upper_node});
  }
  if (graph.loops() != genus)
    return make_error("reeb_loops_mismatch",
                      "the simplified Reeb graph has " + std::to_string(graph.loops()) +
                          " loops but the surface has genus " + std::to_string(genus));
  return graph;
}

std::vector<ReebChart> describe_charts(const ShapeSignature& s, double area, double max_f) {
  std::vector<ReebChart> charts;
  for (int id = 0; id < int(s.partition.charts.size()); ++id) {
    const PartitionChart& c = s.partition.charts[id];
    ReebChart chart;
    chart.id = id;
    chart.lower_node = c.lower_node;
    chart.upper_node = c.upper_node;
    const bool lower_is_extremum = s.reeb_graph.nodes[c.lower_node].kind != CriticalKind::saddle;
    const bool upper_is_extremum = s.reeb_graph.nodes[c.upper_node].kind != CriticalKind::saddle;
    chart.type = lower_is_extremum || upper_is_extremum ? ChartType::disk : ChartType::annulus;
    chart.area_ratio = c.area / area;
    chart.f_span_ratio =
        (s.reeb_graph.nodes[c.upper_node].f - s.reeb_graph.nodes[c.lower_node].f) / max_f;
    if (chart.type == ChartType::disk)
      chart.boundary_perimeters = {lower_is_extremum ? c.upper_perimeter : c.lower_perimeter};
    else
      chart.boundary_perimeters = {std::min(c.lower_perimeter, c.upper_perimeter),
                                   std::max(c.lower_perimeter, c.upper_perimeter)};
    chart.face_count = c.face_count;
    chart.euler_characteristic = c.euler_characteristic;
    charts.push_back(chart);
  }
  return charts;
}

// rho = 0 at the chart's extremum, or at the annulus boundary of shorter perimeter.
std::vector<ChartFrame> chart_frames(const ShapeSignature& s, double span_floor) {
  std::vector<ChartFrame> frames;
  for (const ReebChart& chart : s.charts) {
    const PartitionChart& c = s.partition.charts[chart.id];
    const double lower = s.reeb_graph.nodes[c.lower_node].f,
                 upper = s.reeb_graph.nodes[c.upper_node].f;
    bool origin_is_lower;
    if (chart.type == ChartType::disk)
      origin_is_lower = s.reeb_graph.nodes[c.lower_node].kind != CriticalKind::saddle;
    else
      origin_is_lower = c.lower_perimeter <= c.upper_perimeter;
    frames.push_back({origin_is_lower ? lower : upper, origin_is_lower ? upper : lower, chart.type,
                      std::max(upper - lower, span_floor)});
  }
  return frames;
}

Result<bool> check_chart_topology(const std::vector<ReebChart>& charts, const ReebGraph& graph) {
  for (const ReebChart& c : charts) {
    if (graph.nodes[c.lower_node].kind != CriticalKind::saddle &&
        graph.nodes[c.upper_node].kind != CriticalKind::saddle)
      return make_error("mesh_too_coarse",
                        "the Reeb graph is a single arc from a minimum to a maximum: the mesh is "
                        "too coarse to separate its feature points");
    const int expected = c.type == ChartType::disk ? 1 : 0;
    if (c.euler_characteristic != expected)
      return make_error("reeb_chart_topology", "chart " + std::to_string(c.id) + " is a " +
                                                   chart_type_name(c.type) +
                                                   " but has Euler characteristic " +
                                                   std::to_string(c.euler_characteristic));
  }
  return true;
}

// The vertices within 1.5 radii of a cut's cap centre: the cut's end, not the shape's.
std::vector<char> cut_ends(int vertices, const FastMarchingSolver& solver,
                           std::span<const HoleCap> cuts, const AnalysisDeadline& deadline) {
  std::vector<char> near(std::size_t(vertices), 0);
  for (const HoleCap& cap : cuts) {
    if (deadline.reached()) break;  // the caller checks it: the points then mean nothing
    const double reach = 1.5 * cap.radius;
    const std::vector<double> d = solver.distances(std::span(&cap.centre, 1), reach, deadline);
    for (std::size_t v = 0; v < near.size(); ++v)
      if (d[v] <= reach) near[v] = 1;
  }
  return near;
}

// Feature points at a cut's end are dropped, unless fewer than two would be left (a single arc
// from a minimum to a maximum has no charts to speak of).
void drop_cut_ends(FeaturePoints& points, const std::vector<char>& near_cut) {
  std::vector<int> kept;
  for (int v : points.vertices)
    if (!near_cut[std::size_t(v)]) kept.push_back(v);
  if (kept.size() >= 2) points.vertices = std::move(kept);
}

// Charts holding a piece of a triangle around a cap's centre, but for a tip's disk reaching the
// cut (its minimum away from the cut): that one is a piece of the tip's chart in the whole.
void mark_charts_over_cuts(ShapeSignature& s, const TriangleMesh& mesh,
                           std::span<const HoleCap> cuts, const std::vector<char>& near_cut) {
  if (cuts.empty()) return;
  std::vector<char> centre(std::size_t(mesh.vertex_count()), 0);
  for (const HoleCap& cap : cuts) centre[std::size_t(cap.centre)] = 1;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const Triangle& tri = mesh.triangles[std::size_t(t)];
    if (!centre[tri[0]] && !centre[tri[1]] && !centre[tri[2]]) continue;
    for (int k = s.partition.piece_offsets[t]; k < s.partition.piece_offsets[t + 1]; ++k)
      s.charts[std::size_t(s.partition.piece_chart[std::size_t(k)])].over_cut = true;
  }
  for (ReebChart& chart : s.charts) {
    const ReebNode& lower = s.reeb_graph.nodes[std::size_t(chart.lower_node)];
    if (chart.type == ChartType::disk && lower.kind == CriticalKind::minimum &&
        !near_cut[std::size_t(lower.vertex)])
      chart.over_cut = false;
  }
}

}  // namespace

Result<ShapeSignature> compute_shape_signature(const TriangleMesh& mesh, int genus,
                                               const SignatureOptions& options,
                                               const AnalysisDeadline& deadline,
                                               std::span<const HoleCap> cuts) {
  ShapeSignature s;
  s.genus = genus;
  StageClock clock;
  if (auto stop = deadline.reached()) return *stop;
  auto connectivity = MeshConnectivity::build(mesh);
  if (!connectivity) return connectivity.error();
  s.surface_area = surface_area(mesh);
  s.timings_ms.connectivity = clock.lap();
  if (auto stop = deadline.reached()) return *stop;
  const FastMarchingSolver solver(mesh, deadline);
  if (auto stop = deadline.reached()) return *stop;  // a solver cut short is empty
  s.timings_ms.geodesic_setup = clock.lap();

  s.feature_points = feature_points(mesh, *connectivity, solver, options.feature_points, deadline);
  if (auto stop = deadline.reached()) return *stop;  // the points of cut-short runs mean nothing
  const std::vector<char> near_cut =
      cuts.empty() ? std::vector<char>{} : cut_ends(mesh.vertex_count(), solver, cuts, deadline);
  if (auto stop = deadline.reached()) return *stop;
  if (!cuts.empty()) drop_cut_ends(s.feature_points, near_cut);
  s.timings_ms.feature_points = clock.lap();

  std::vector<double> distances = solver.distances(
      s.feature_points.vertices, std::numeric_limits<double>::infinity(), deadline);
  if (auto stop = deadline.reached()) return *stop;
  // Overflowed lengths would make f infinite, and an f without a strict order would cut triangles
  // into no pieces at all.
  for (std::size_t v = 0; v < distances.size(); ++v)
    if (!std::isfinite(distances[v]))
      return make_error("reeb_graph_inconsistent",
                        "the geodesic distance to vertex " + std::to_string(v) + " is not finite");
  s.f = strictly_ordered(distances);
  const double max_f = *std::max_element(s.f.begin(), s.f.end());
  s.timings_ms.morse_function = clock.lap();

  std::vector<ReebNode> nodes;
  std::vector<int> node_vertices;
  for (const CriticalPoint& c : critical_points(*connectivity, s.f)) {
    nodes.push_back({c.vertex, s.f[c.vertex], c.kind});
    node_vertices.push_back(c.vertex);
  }
  s.unsimplified_nodes = int(nodes.size());
  s.timings_ms.critical_points = clock.lap();
  if (auto stop = deadline.reached()) return *stop;

  // Full Reeb graph, checked; simplified by persistence; its charts merged accordingly.
  auto cut = partition_into_charts(mesh, *connectivity, s.f, node_vertices, PartitionDetail::graph);
  if (!cut) return cut.error();
  auto full_graph = checked_graph(nodes, *cut, genus);
  if (!full_graph) return full_graph.error();
  const Simplification simplified =
      simplify_by_persistence(*full_graph, options.persistence_fraction * max_f, cut->contacts);
  s.timings_ms.reeb_graph = clock.lap();
  if (auto stop = deadline.reached()) return *stop;

  auto partition = merge_charts(mesh, *connectivity, s.f, node_vertices, *cut, simplified.arc_of,
                                simplified.arcs);
  if (!partition) return partition.error();
  s.partition = std::move(*partition);
  auto graph = simplified_graph(nodes, simplified, s.partition, genus);
  if (!graph) return graph.error();
  s.reeb_graph = std::move(*graph);
  s.charts = describe_charts(s, s.surface_area, max_f);
  auto topology = check_chart_topology(s.charts, s.reeb_graph);
  if (!topology) return topology.error();
  s.timings_ms.charts = clock.lap();
  if (auto stop = deadline.reached()) return *stop;

  const std::vector<ChartFrame> frames = chart_frames(s, options.span_floor_fraction * max_f);
  const std::vector<Signature> signatures = stretching_signatures(mesh, s.f, s.partition, frames);
  for (ReebChart& chart : s.charts) chart.signature = signatures[chart.id];
  mark_charts_over_cuts(s, mesh, cuts, near_cut);
  s.timings_ms.signatures = clock.lap();
  return s;
}

void scale_lengths(ShapeSignature& s, int exponent) {
  auto length = [exponent](double& x) { x = saturating_ldexp(x, exponent); };
  auto area = [exponent](double& x) { x = saturating_ldexp(x, 2 * exponent); };
  area(s.surface_area);
  length(s.feature_points.diameter);
  for (double& x : s.f) length(x);
  for (ReebNode& node : s.reeb_graph.nodes) length(node.f);
  for (double& x : s.partition.levels) length(x);
  for (PartitionChart& c : s.partition.charts) {
    area(c.area);
    length(c.lower_perimeter);
    length(c.upper_perimeter);
  }
  for (ChartContact& c : s.partition.contacts) length(c.length);
  for (ReebChart& c : s.charts)
    for (double& x : c.boundary_perimeters) length(x);
}

}  // namespace reebdex
