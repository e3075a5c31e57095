#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <vector>

#include "api/signature_json.h"
#include "core/drawing/segmentation_ply.h"
#include "core/drawing/segmentation_svg.h"
#include "core/drawing/signature_curves_svg.h"
#include "core/pipeline/mesh_analysis.h"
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

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  if (file) return true;
  std::fprintf(stderr, "reebdex: cannot write %s\n", path.c_str());
  return false;
}

// "3,5,8" -> {3, 5, 8}; nullopt for anything else.
std::optional<std::vector<int>> chart_list(const std::string& text) {
  std::vector<int> ids;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, comma - at);
    char* end = nullptr;
    errno = 0;
    const long id = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || id < 0 || id > INT_MAX || errno == ERANGE)
      return std::nullopt;
    ids.push_back(int(id));
    at = comma + 1;
  }
  return ids;
}

// --segmentation (PLY), --render (SVG picture of the charts), --plot (SVG of λ(ρ)).
bool write_drawings(const CommandLine& line, const std::string& path, const MeshAnalysis& a,
                    const std::vector<int>& charts) {
  const ShapeSignature& s = a.signature;
  const std::string name = std::filesystem::path(path).filename().string();
  if (auto out = line.value("segmentation"))
    if (!write_file(*out,
                    segmentation_ply(a.clean.mesh, s.f, s.partition, s.feature_points.vertices,
                                     0.01 * s.feature_points.diameter)))
      return false;
  if (auto out = line.value("render"))
    if (!write_file(
            *out, segmentation_svg(a.clean.mesh, s.f, s.partition, s.feature_points.vertices,
                                   name + ": " + std::to_string(s.charts.size()) + " Reeb charts")))
      return false;
  for (int id : charts)
    if (id >= int(s.charts.size()))
      std::fprintf(stderr, "reebdex: warning: no chart %d (the mesh has charts 0 to %zu)\n", id,
                   s.charts.size() - 1);
  if (auto out = line.value("plot"))
    if (!write_file(*out, signature_curves_svg(s, charts, name + ": stretching signatures")))
      return false;
  return true;
}

}  // namespace

int run_signature_command(int argc, char** argv) {
  const CommandLine line(argc, argv, 2, {"json"});
  if (!line.problem().empty() || line.positional().size() != 1) {
    std::fprintf(stderr,
                 "usage: reebdex signature MESH [--json] [--segmentation OUT.ply] "
                 "[--render OUT.svg] [--plot OUT.svg [--charts ID,ID,...]]\n");
    return 2;
  }
  std::vector<int> charts;
  if (auto text = line.value("charts")) {
    auto ids = chart_list(*text);
    if (!ids) {
      std::fprintf(stderr, "reebdex: --charts takes chart ids separated by commas, e.g. 0,3,4\n");
      return 2;
    }
    charts = *ids;
  }
  const std::string& path = line.positional()[0];
  auto analysis = analyse_mesh_file(path, analysis_options(line));
  if (!analysis) {
    if (line.has("json")) std::cout << error_to_json(analysis.error()).dump() << '\n';
    std::fprintf(stderr, "reebdex: %s: %s (%s)\n", path.c_str(), analysis.error().message.c_str(),
                 analysis.error().code.c_str());
    return 1;
  }
  if (!write_drawings(line, path, *analysis, charts)) return 1;
  if (line.has("json"))
    std::cout << analysis_to_json(*analysis).dump() << '\n';
  else
    print_summary(path, *analysis);
  return 0;
}

}  // namespace reebdex
