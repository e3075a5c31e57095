// `reebdex bench`: the per-stage cost of the signature pipeline on real meshes, as a Markdown
// table of medians over several runs (single thread), and the growth exponent between sizes.
// With --check-gaps, also the longest time between two checks of the analysis's deadline (how
// late a timeout or a gone client can be noticed).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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

constexpr int kStages = 12;
const char* kStageNames[kStages] = {"read",           "simplify",    "clean",      "connectivity",
                                    "geodesic setup", "feature pts", "f",          "critical",
                                    "Reeb graph",     "charts",      "signatures", "total"};

std::array<double, kStages> stage_times(const MeshAnalysis& a) {
  const StageTimings& t = a.signature.timings_ms;
  return {a.read_ms,        a.simplify_ms,    a.clean_ms,       t.connectivity,
          t.geodesic_setup, t.feature_points, t.morse_function, t.critical_points,
          t.reeb_graph,     t.charts,         t.signatures,     a.total_ms()};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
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
  std::vector<std::pair<double, double>> sizes;  // (vertices, total ms)
  for (const std::string& path : args.meshes) {
    auto read = file_bytes(path);
    if (!read) return std::fprintf(stderr, "%s\n", read.error().message.c_str()), 1;
    std::string bytes = std::move(*read);
    MeshFormat format = mesh_format_from_name(path);
    if (subdivide > 0) {
      auto first = analyse_mesh_bytes(bytes, format, options);
      if (!first) {
        std::fprintf(stderr, "%s: %s\n", path.c_str(), first.error().message.c_str());
        return 1;
      }
      TriangleMesh mesh = first->clean.mesh;
      for (int k = 0; k < subdivide; ++k) mesh = midpoint_subdivision(mesh);
      bytes = off_text(mesh);
      format = MeshFormat::off;
    }
    std::vector<std::vector<double>> samples(kStages);
    int vertices = 0;
    for (int run = 0; run < runs; ++run) {
      run_start = last_check = Clock::now();
      auto a = analyse_mesh_bytes(bytes, format, options);
      if (!a) {
        std::fprintf(stderr, "%s: %s\n", path.c_str(), a.error().message.c_str());
        return 1;
      }
      vertices = a->clean.mesh.vertex_count();
      const auto t = stage_times(*a);
      for (int i = 0; i < kStages; ++i) samples[i].push_back(t[i]);
    }
    std::string name = path.substr(path.find_last_of('/') + 1);
    if (subdivide > 0) name += " (subdivided x" + std::to_string(subdivide) + ")";
    std::printf("| %s | %d |", name.c_str(), vertices);
    for (int i = 0; i < kStages; ++i) std::printf(" %.2f |", median(samples[i]));
    std::printf("\n");
    sizes.emplace_back(vertices, median(samples[kStages - 1]));
    if (args.check_gaps) {
      std::printf("longest gap between deadline checks: %.1f ms, ending %.0f ms into a run\n",
                  longest_gap_ms, gap_end_ms);
      longest_gap_ms = 0;
    }
    std::fflush(stdout);
  }
  for (std::size_t i = 1; i < sizes.size(); ++i)
    std::printf("growth exponent %zu->%zu: %.2f\n", i, i + 1,
                std::log(sizes[i].second / sizes[i - 1].second) /
                    std::log(sizes[i].first / sizes[i - 1].first));
  std::printf("medians of %d runs, milliseconds, one thread\n", runs);
  return 0;
}

}  // namespace

int run_bench_command(int argc, char** argv) {
  BenchArguments args;
  if (auto exit_code = parse_bench_arguments(argc, argv, args)) return *exit_code;
  return run_bench(args);
}

}  // namespace reebdex
