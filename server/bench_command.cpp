// `reebdex bench`: the per-stage cost of the signature pipeline on real meshes, as a Markdown
// table of medians over several runs (single thread), and the growth exponent between sizes.
// With --check-gaps, also the longest time between two checks of the analysis's deadline (how
// late a timeout or a gone client can be noticed). Folders are walked like `reebdex index` does;
// a mesh that is refused is listed with its error code and the others are still timed, and the
// totals over all meshes are summarised (median, 95th percentile, the slowest).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/drawing/chart_thumbnail.h"
#include "core/mesh/mesh_writing.h"
#include "core/pipeline/mesh_analysis.h"
#include "server/command_app.h"
#include "server/commands.h"
#include "server/mesh_files.h"
#include "server/setting_flags.h"

namespace reebdex {
namespace {

// What `reebdex bench` was asked to measure.
struct BenchArguments {
  std::vector<std::string> meshes;
  int runs = 11;
  int subdivide = 0;  // midpoint subdivisions of each cleaned mesh before timing
  bool check_gaps = false;
  SettingTexts settings;
};

// The analysis's stages and their total, then the thumbnail a write makes from the analysis
// (core/drawing/chart_thumbnail.h), which is not part of the analysis.
constexpr int kStages = 15, kTotal = 13;
const char* kStageNames[kStages] = {"read",           "simplify",    "clean",      "connectivity",
                                    "geodesic setup", "feature pts", "f",          "critical",
                                    "Reeb graph",     "charts",      "signatures", "spectrum",
                                    "rigid",          "total",       "thumbnail"};

std::array<double, kStages> stage_times(const MeshAnalysis& a) {
  const StageTimings& t = a.signature.timings_ms;
  const auto start = std::chrono::steady_clock::now();
  (void)chart_thumbnail_png(a.clean.mesh, a.signature);
  const double thumbnail_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return {a.read_ms,        a.simplify_ms,    a.clean_ms,        t.connectivity, t.geodesic_setup,
          t.feature_points, t.morse_function, t.critical_points, t.reeb_graph,   t.charts,
          t.signatures,     a.spectrum_ms,    a.rigid_ms,        a.total_ms(),   thumbnail_ms};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// The value below which a fraction q of the values lie (nearest rank).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t rank = static_cast<std::size_t>(std::ceil(q * double(v.size())));
  return v[std::min(v.size() - 1, rank > 0 ? rank - 1 : 0)];
}

struct TimedMesh {
  std::string name;
  int vertices = 0;
  double total_ms = 0;
};

// Median, 95th percentile and the five slowest meshes, and the refusals by error code.
void print_summary(std::vector<TimedMesh> timed, const std::vector<std::string>& refusals) {
  std::vector<double> totals;
  for (const TimedMesh& t : timed) totals.push_back(t.total_ms);
  std::printf(
      "%zu meshes timed, %zu refused: total per mesh median %.2f ms, p95 %.2f ms, max %.2f ms\n",
      timed.size(), refusals.size(), median(totals), quantile(totals, 0.95),
      totals.empty() ? 0.0 : *std::max_element(totals.begin(), totals.end()));
  std::sort(timed.begin(), timed.end(),
            [](const TimedMesh& a, const TimedMesh& b) { return a.total_ms > b.total_ms; });
  for (std::size_t i = 0; i < std::min<std::size_t>(5, timed.size()); ++i)
    std::printf("slowest %zu: %s, %d vertices, %.2f ms\n", i + 1, timed[i].name.c_str(),
                timed[i].vertices, timed[i].total_ms);
  for (const std::string& refusal : refusals) std::printf("refused: %s\n", refusal.c_str());
}

std::optional<int> parse_bench_arguments(int argc, char** argv, BenchArguments& args) {
  CommandApp app("bench",
                 "Per-stage timings (median over runs, one thread) of the signature pipeline.");
  add_required(app, "MESH", args.meshes, "", "the meshes to time");
  add_whole_number(app, "--runs", args.runs, 1, 100000, "runs per mesh");
  add_whole_number(app, "--subdivide", args.subdivide, 0, 8,
                   "midpoint subdivisions of each cleaned mesh before timing");
  app.add_flag("--check-gaps", args.check_gaps,
               "also report the longest time between two checks of the analysis deadline");
  add_setting_flags(app, args.settings);
  return app.parse_line(argc, argv);
}

int run_bench(const BenchArguments& args) {
  const int runs = args.runs, subdivide = args.subdivide;
  AnalysisOptions options = settings_with(args.settings).analysis;
  // Every stage on one thread, the spectrum after the signature, so that each column is its own
  // and the total their sum (the daemon computes the spectrum beside the signature).
  options.spectrum_beside_signature = false;
  // Longest interval between deadline checks, and when (ms from the start of the run) it ended.
  using Clock = std::chrono::steady_clock;
  Clock::time_point run_start, last_check;
  double longest_gap_ms = 0, gap_end_ms = 0;
  if (args.check_gaps)
    options.deadline = AnalysisDeadline::after(0, [&] {
      const Clock::time_point now = Clock::now();
      const double gap = std::chrono::duration<double, std::milli>(now - last_check).count();
      if (gap > longest_gap_ms) {
        longest_gap_ms = gap;
        gap_end_ms = std::chrono::duration<double, std::milli>(now - run_start).count();
      }
      last_check = now;
      return false;
    });

  std::printf("| mesh | vertices |");
  for (const char* name : kStageNames) std::printf(" %s |", name);
  std::printf("\n|---|---:|");
  for (int i = 0; i < kStages; ++i) std::printf("---:|");
  std::printf("\n");
  // Files in the order given (a size series reads left to right), folders expanded in place.
  std::vector<MeshFile> files;
  for (const std::string& path : args.meshes) {
    MeshFileSearch found = find_mesh_files({path});
    if (!found.unreadable.empty()) {
      const UnreadableEntry& first = found.unreadable.front();
      return std::fprintf(stderr, "%s: %s\n", first.path.c_str(), first.error.message.c_str()), 1;
    }
    for (MeshFile& file : found.files) files.push_back(std::move(file));
  }
  std::vector<TimedMesh> timed;
  std::vector<std::string> refusals;  // "file: code: message"
  auto refuse = [&](const MeshFile& file, const Error& error) {
    refusals.push_back(file.id + ": " + error.code + ": " + error.message);
  };
  for (const MeshFile& file : files) {
    const std::string& path = file.path;
    auto read = file_bytes(path);
    if (!read) return std::fprintf(stderr, "%s\n", read.error().message.c_str()), 1;
    std::string bytes = std::move(*read);
    MeshFormat format = mesh_format_from_name(path);
    if (subdivide > 0) {
      auto first = analyse_mesh_bytes(bytes, format, options);
      if (!first) {
        refuse(file, first.error());
        continue;
      }
      TriangleMesh mesh = first->clean.mesh;
      for (int k = 0; k < subdivide; ++k) mesh = midpoint_subdivision(mesh);
      bytes = off_text(mesh);
      format = MeshFormat::off;
    }
    std::vector<std::vector<double>> samples(kStages);
    int vertices = 0;
    std::optional<Error> refused;
    for (int run = 0; run < runs && !refused; ++run) {
      run_start = last_check = Clock::now();
      auto a = analyse_mesh_bytes(bytes, format, options);
      if (!a) {
        refused = a.error();
        break;
      }
      vertices = a->clean.mesh.vertex_count();
      const auto t = stage_times(*a);
      for (int i = 0; i < kStages; ++i) samples[i].push_back(t[i]);
    }
    if (refused) {
      refuse(file, *refused);
      continue;
    }
    std::string name = file.id;
    if (subdivide > 0) name += " (subdivided x" + std::to_string(subdivide) + ")";
    std::printf("| %s | %d |", name.c_str(), vertices);
    for (int i = 0; i < kStages; ++i) std::printf(" %.2f |", median(samples[i]));
    std::printf("\n");
    timed.push_back({name, vertices, median(samples[kTotal])});
    if (args.check_gaps) {
      std::printf("longest gap between deadline checks: %.1f ms, ending %.0f ms into a run\n",
                  longest_gap_ms, gap_end_ms);
      longest_gap_ms = 0;
    }
    std::fflush(stdout);
  }
  // Between sizes of one shape (a few files, usually --subdivide runs); meaningless across a set.
  if (timed.size() <= 8)
    for (std::size_t i = 1; i < timed.size(); ++i)
      std::printf("growth exponent %zu->%zu: %.2f\n", i, i + 1,
                  std::log(timed[i].total_ms / timed[i - 1].total_ms) /
                      std::log(double(timed[i].vertices) / timed[i - 1].vertices));
  std::printf("medians of %d runs, milliseconds, one thread\n", runs);
  print_summary(timed, refusals);
  return refusals.empty() ? 0 : 3;
}

}  // namespace

int run_bench_command(int argc, char** argv) {
  BenchArguments args;
  if (auto exit_code = parse_bench_arguments(argc, argv, args)) return *exit_code;
  return run_bench(args);
}

}  // namespace reebdex
