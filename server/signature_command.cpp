#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <vector>

#include "api/json_text.h"
#include "api/signature_json.h"
#include "core/drawing/segmentation_ply.h"
#include "core/drawing/segmentation_svg.h"
#include "core/drawing/signature_curves_svg.h"
#include "core/pipeline/mesh_analysis.h"
#include "server/command_app.h"
#include "server/commands.h"
#include "server/setting_flags.h"

namespace reebdex {
namespace {

// What `reebdex signature` was asked to do.
struct SignatureArguments {
  std::string mesh;
  bool json = false;
  std::string segmentation, render, plot;  // files to write; empty: none
  std::vector<int> charts;                 // the charts --plot draws; empty: all
  SettingTexts settings;
};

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
bool write_drawings(const SignatureArguments& args, const MeshAnalysis& a) {
  const ShapeSignature& s = a.signature;
  const std::string name = std::filesystem::path(args.mesh).filename().string();
  if (!args.segmentation.empty() &&
      !write_file(args.segmentation,
                  segmentation_ply(a.clean.mesh, s.f, s.partition, s.feature_points.vertices,
                                   0.01 * s.feature_points.diameter)))
    return false;
  if (!args.render.empty() &&
      !write_file(args.render,
                  segmentation_svg(a.clean.mesh, s.f, s.partition, s.feature_points.vertices,
                                   name + ": " + std::to_string(s.charts.size()) + " Reeb charts")))
    return false;
  for (int id : args.charts)
    if (id >= int(s.charts.size()))
      std::fprintf(stderr, "reebdex: warning: no chart %d (the mesh has charts 0 to %zu)\n", id,
                   s.charts.size() - 1);
  if (!args.plot.empty() &&
      !write_file(args.plot,
                  signature_curves_svg(s, args.charts, name + ": stretching signatures")))
    return false;
  return true;
}

std::optional<int> parse_signature_arguments(int argc, char** argv, SignatureArguments& args) {
  CommandApp app("signature", "Reeb charts and stretching signatures of one mesh.");
  add_required(app, "MESH", args.mesh, "",
               "the mesh: OFF, OBJ, PLY, STL, glTF/GLB, 3MF, Collada or FBX");
  app.add_flag("--json", args.json, "print the analysis as JSON");
  app.add_option("--segmentation", args.segmentation, "write the charts as a coloured PLY")
      ->type_name("OUT.ply");
  app.add_option("--render", args.render, "write a picture of the charts")->type_name("OUT.svg");
  app.add_option("--plot", args.plot, "write the charts' stretching signatures")
      ->type_name("OUT.svg");
  std::string charts;
  app.add_option("--charts", charts, "the charts --plot draws (default: all)")
      ->type_name("ID,ID,...")
      ->check(accepting([](const std::string& text) { return bool(chart_list(text)); },
                        "chart ids separated by commas (e.g. 0,3,4)"));
  add_setting_flags(app, args.settings);
  if (auto exit_code = app.parse_line(argc, argv)) return exit_code;
  if (!charts.empty()) args.charts = *chart_list(charts);
  return std::nullopt;
}

int run_signature(const SignatureArguments& args) {
  auto analysis = analyse_mesh_file(args.mesh, settings_with(args.settings).analysis);
  if (!analysis) {
    if (args.json) std::cout << json_text(error_to_json(analysis.error())) << '\n';
    std::fprintf(stderr, "reebdex: %s: %s (%s)\n", args.mesh.c_str(),
                 analysis.error().message.c_str(), analysis.error().code.c_str());
    return 1;
  }
  if (!write_drawings(args, *analysis)) return 1;
  if (args.json)
    std::cout << json_text(analysis_to_json(*analysis)) << '\n';
  else
    print_summary(args.mesh, *analysis);
  return 0;
}

}  // namespace

int run_signature_command(int argc, char** argv) {
  SignatureArguments args;
  if (auto exit_code = parse_signature_arguments(argc, argv, args)) return *exit_code;
  return run_signature(args);
}

}  // namespace reebdex
