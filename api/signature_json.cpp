#include "api/signature_json.h"

namespace reebdex {
namespace {

nlohmann::json position_json(Vec3 p) {
  return nlohmann::json::array({p.x, p.y, p.z});
}

nlohmann::json graph_json(const ReebGraph& graph) {
  nlohmann::json nodes = nlohmann::json::array(), arcs = nlohmann::json::array();
  for (int id = 0; id < int(graph.nodes.size()); ++id) {
    const ReebNode& n = graph.nodes[id];
    nodes.push_back(
        {{"id", id}, {"vertex", n.vertex}, {"f", n.f}, {"kind", critical_kind_name(n.kind)}});
  }
  for (const ReebArc& a : graph.arcs) arcs.push_back({{"from", a.lower}, {"to", a.upper}});
  return {{"nodes", nodes}, {"arcs", arcs}, {"loops", graph.loops()}};
}

nlohmann::json chart_json(const ReebChart& c) {
  return {{"id", c.id},
          {"type", chart_type_name(c.type)},
          {"arc", c.id},
          {"nodes", {c.lower_node, c.upper_node}},
          {"area_ratio", c.area_ratio},
          {"f_span_ratio", c.f_span_ratio},
          {"boundary_perimeters", c.boundary_perimeters},
          {"face_count", c.face_count},
          {"euler_characteristic", c.euler_characteristic},
          {"signature", c.signature}};
}

// The rigid terms as the index stores them, raw like the spectrum; null when there are none.
nlohmann::json rigid_terms_json(const MeshAnalysis& analysis) {
  if (analysis.rigid.empty()) return nullptr;
  return {{"version", kPanoramaVersion},
          {"size", analysis.rigid.size()},
          {"panorama", analysis.rigid},
          {"d2", analysis.d2}};
}

}  // namespace

nlohmann::json analysis_to_json(const MeshAnalysis& analysis) {
  const TriangleMesh& mesh = analysis.clean.mesh;
  const ShapeSignature& s = analysis.signature;
  nlohmann::json features = nlohmann::json::array(), charts = nlohmann::json::array();
  for (int v : s.feature_points.vertices)
    features.push_back({{"vertex", v}, {"position", position_json(mesh.positions[v])}});
  for (const ReebChart& c : s.charts) charts.push_back(chart_json(c));
  return {{"signature_version", kSignatureVersion},
          {"vertices", mesh.vertex_count()},
          {"faces", mesh.triangle_count()},
          {"genus", s.genus},
          {"surface_area", s.surface_area},
          {"geodesic_diameter", s.feature_points.diameter},
          {"repairs", repairs_to_json(analysis.clean.repairs)},
          {"feature_points", features},
          {"critical_points_before_simplification", s.unsimplified_nodes},
          {"reeb_graph", graph_json(s.reeb_graph)},
          {"charts", charts},
          {"spectrum", analysis.spectrum},
          {"rigid", rigid_terms_json(analysis)},
          {"timings_ms", timings_to_json(analysis)}};
}

nlohmann::json repairs_to_json(const std::vector<Repair>& repairs) {
  nlohmann::json out = nlohmann::json::array();
  for (const Repair& r : repairs)
    out.push_back({{"kind", r.kind}, {"count", r.count}, {"message", r.message}});
  return out;
}

nlohmann::json error_to_json(const Error& error) {
  return {{"error", {{"code", error.code}, {"message", error.message}}}};
}

nlohmann::json timings_to_json(const MeshAnalysis& a) {
  const StageTimings& t = a.signature.timings_ms;
  return {{"read", a.read_ms},
          {"simplify", a.simplify_ms},
          {"clean", a.clean_ms},
          {"connectivity", t.connectivity},
          {"geodesic_setup", t.geodesic_setup},
          {"feature_points", t.feature_points},
          {"morse_function", t.morse_function},
          {"critical_points", t.critical_points},
          {"reeb_graph", t.reeb_graph},
          {"charts", t.charts},
          {"signatures", t.signatures},
          {"spectrum", a.spectrum_ms},
          {"rigid", a.rigid_ms},
          {"total", a.total_ms()}};
}

}  // namespace reebdex
