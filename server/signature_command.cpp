#include <cstdio>
#include <fstream>
#include <iostream>

#include "api/signature_json.h"
#include "core/mesh_analysis.h"
#include "core/segmentation_ply.h"
#include "server/analysis_options.h"
#include "server/command_line.h"
#include "server/commands.h"

namespace reebdex {
namespace {

void print_summary(const std::string& path, const MeshAnalysis& a) {
  const ShapeSignature& s = a.signature;
  int disks = 0;
  for (const ReebChart& c : s.charts) disks += c.type == ChartType::disk;
  std::printf("%s: %d vertices, %d faces, genus %d\n", path.c_str(), a.clean.mesh.vertex_count(),
              a.clean.mesh.triangle_count(), s.genus);
  for (const Repair& r : a.clean.repairs) std::printf("  repair: %s\n", r.message.c_str());
  std::printf(
      "  %zu feature points; Reeb graph: %zu nodes (%d before simplification), %zu arcs, "
      "%d loops\n",
      s.feature_points.vertices.size(), s.reeb_graph.nodes.size(), s.unsimplified_nodes,
      s.reeb_graph.arcs.size(), s.reeb_graph.loops());
  std::printf("  %zu charts: %d disks, %zu annuli\n", s.charts.size(), disks,
              s.charts.size() - disks);
  for (const ReebChart& c : s.charts)
    std::printf(
        "    chart %2d %-7s area %5.1f%%  f-span %5.1f%%  lambda(0.5)=%.3f lambda(1)=%.3f\n", c.id,
        chart_type_name(c.type), 100 * c.area_ratio, 100 * c.f_span_ratio, c.signature[31],
        c.signature[63]);
  std::printf("  %.1f ms in all\n", a.total_ms());
}

}  // namespace

int run_signature_command(int argc, char** argv) {
  const CommandLine line(argc, argv, 2, {"json"});
  if (!line.problem().empty() || line.positional().size() != 1) {
    std::fprintf(stderr, "usage: reebdex signature MESH [--json] [--segmentation OUT.ply]\n");
    return 2;
  }
  const std::string& path = line.positional()[0];
  auto analysis = analyse_mesh_file(path, analysis_options(line));
  if (!analysis) {
    if (line.has("json")) std::cout << error_to_json(analysis.error()).dump() << '\n';
    std::fprintf(stderr, "reebdex: %s: %s (%s)\n", path.c_str(), analysis.error().message.c_str(),
                 analysis.error().code.c_str());
    return 1;
  }
  if (auto out = line.value("segmentation")) {
    const ShapeSignature& s = analysis->signature;
    std::ofstream file(*out, std::ios::binary);
    file << segmentation_ply(analysis->clean.mesh, s.f, s.partition, s.feature_points.vertices,
                             0.01 * s.feature_points.diameter);
    if (!file) {
      std::fprintf(stderr, "reebdex: cannot write %s\n", out->c_str());
      return 1;
    }
  }
  if (line.has("json"))
    std::cout << analysis_to_json(*analysis).dump() << '\n';
  else
    print_summary(path, *analysis);
  return 0;
}

}  // namespace reebdex
