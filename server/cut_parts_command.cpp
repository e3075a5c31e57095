// `reebdex cut-parts DIR --labels labels.csv --out OUT`: the partial benchmark's queries (docs/
// matching.md, Partial similarity). Each labelled mesh is analysed, and around its first feature
// points (the tips of its limbs, head, tail) the geodesic ball of 20, 30 or 40 % of its geodesic
// diameter is cut out and left open, as a scan of a part would be. OUT gets the parts as OFF
// files named SOURCE-partK.off (SOURCE the source's file stem, so that an evaluation can leave
// each part's own source out) and labels.csv (part,class: the source's class).
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/evaluation/part_cutting.h"
#include "core/geodesics/fast_marching.h"
#include "core/mesh/mesh_writing.h"
#include "core/pipeline/mesh_analysis.h"
#include "server/command_app.h"
#include "server/commands.h"
#include "server/csv_text.h"
#include "server/labels_csv.h"

namespace reebdex {
namespace {

struct CutPartsArguments {
  std::string dir, labels, out;
  int parts = 3;            // per mesh, around its first feature points
  int min_triangles = 200;  // smaller cuts (a ball that caught a sliver) are not kept
};

std::optional<int> parse_cut_parts_arguments(int argc, char** argv, CutPartsArguments& args) {
  CommandApp app("cut-parts",
                 "Open parts (geodesic balls around feature points) cut out of labelled meshes.");
  add_required(app, "DIR", args.dir, "", "the folder of the meshes");
  add_required(app, "--labels", args.labels, "labels.csv", "file,class per mesh of DIR");
  add_required(app, "--out", args.out, "OUT", "the folder to write the parts into (made)");
  add_whole_number(app, "--parts", args.parts, 1, 20, "parts per mesh");
  add_whole_number(app, "--min-triangles", args.min_triangles, 1, 1'000'000,
                   "smaller parts are not kept");
  return app.parse_line(argc, argv);
}

// The parts of one mesh: (file name, mesh) for each kept.
std::vector<std::pair<std::string, TriangleMesh>> parts_of(const std::string& file,
                                                           const MeshAnalysis& analysis,
                                                           const CutPartsArguments& args) {
  const TriangleMesh& mesh = analysis.clean.mesh;
  const FeaturePoints& features = analysis.signature.feature_points;
  const FastMarchingSolver solver(mesh);
  const std::string stem = std::filesystem::path(file).stem().string();
  std::vector<std::pair<std::string, TriangleMesh>> out;
  std::vector<double> distance;
  for (int k = 0; k < args.parts && k < int(features.vertices.size()); ++k) {
    const int centre = features.vertices[std::size_t(k)];
    const int centres[] = {centre};
    solver.distances(centres, distance);
    const double radius = kPartRadiusFractions[k % 3] * features.diameter;
    TriangleMesh part = cut_part(mesh, distance, centre, radius);
    if (part.triangle_count() >= args.min_triangles)
      out.emplace_back(stem + "-part" + std::to_string(k) + ".off", std::move(part));
  }
  return out;
}

int run_cut_parts(const CutPartsArguments& args) {
  auto labels = read_labels_csv(args.labels);
  if (!labels) return std::fprintf(stderr, "reebdex: %s\n", labels.error().message.c_str()), 1;
  std::error_code made;
  std::filesystem::create_directories(args.out, made);
  if (made)
    return std::fprintf(stderr, "reebdex: %s: %s\n", args.out.c_str(), made.message().c_str()), 1;
  std::ofstream part_labels(args.out + "/labels.csv");
  part_labels << "file,class\n";
  int kept = 0, failed = 0;
  for (const auto& [file, label] : *labels) {
    auto analysis = analyse_mesh_file(args.dir + "/" + file);
    if (!analysis) {
      std::fprintf(stderr, "%s: %s: %s\n", file.c_str(), analysis.error().code.c_str(),
                   analysis.error().message.c_str());
      ++failed;
      continue;
    }
    for (const auto& [name, part] : parts_of(file, *analysis, args)) {
      std::ofstream(args.out + "/" + name) << off_text(part);
      part_labels << csv_field(name) << ',' << csv_field(label) << '\n';
      ++kept;
    }
  }
  std::printf("%d parts written to %s from %zu meshes (%d could not be analysed)\n", kept,
              args.out.c_str(), labels->size(), failed);
  return failed ? 3 : 0;
}

}  // namespace

int run_cut_parts_command(int argc, char** argv) {
  CutPartsArguments args;
  if (auto exit_code = parse_cut_parts_arguments(argc, argv, args)) return *exit_code;
  return run_cut_parts(args);
}

}  // namespace reebdex
