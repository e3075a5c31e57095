// `reebdex bench-ranking DIR`: how long ranking takes once the query's charts exist, against
// collections of 106 models (the paper's benchmark size) and 10,000 (real TOSCA signatures,
// copied with each sample perturbed by up to 5 %), on one thread and on all cores.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <random>

#include "core/base/parallel_for.h"
#include "core/matching/chart_set.h"
#include "core/matching/ranking.h"
#include "core/pipeline/mesh_analysis.h"
#include "server/command_app.h"
#include "server/commands.h"
#include "server/setting_flags.h"

namespace reebdex {
namespace {

// What `reebdex bench-ranking` was asked to time.
struct BenchRankingArguments {
  std::string dir;
  int runs = 21;
  SettingTexts settings;
};

std::vector<ChartSet> real_chart_sets(const std::string& dir, const AnalysisOptions& options) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<std::optional<ChartSet>> sets(files.size());
  parallel_for(files.size(), 0, [&](std::size_t i) {
    if (auto a = analyse_mesh_file(files[i], options))
      sets[i] = chart_set(a->signature, a->spectrum);
  });
  std::vector<ChartSet> out;
  for (auto& s : sets)
    if (s) out.push_back(std::move(*s));
  return out;
}

// n models: the real ones, then perturbed copies of them.
std::vector<ChartSet> collection(const std::vector<ChartSet>& real, std::size_t n) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> noise(0.95f, 1.05f);
  std::vector<ChartSet> out;
  for (std::size_t i = 0; i < n; ++i) {
    ChartSet s = real[i % real.size()];
    if (i >= real.size())
      for (auto* charts : {&s.disks, &s.annuli})
        for (ChartDescriptor& c : *charts) {
          for (float& x : c.signature) x *= noise(rng);
          compute_log_signature(c);
        }
    out.push_back(std::move(s));
  }
  return out;
}

double median_ms(const ChartSet& query, const std::vector<ChartSet>& models,
                 const ModelDistanceOptions& options, int threads, int runs) {
  std::vector<double> ms;
  for (int r = 0; r < runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const auto ranked = rank_models(query, models, 10, options, threads);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
    if (ranked.empty()) return -1;
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

std::optional<int> parse_bench_ranking_arguments(int argc, char** argv,
                                                 BenchRankingArguments& args) {
  CommandApp app("bench-ranking", "Ranking time against 106, 1,000 and 10,000 models.");
  add_required(app, "DIR", args.dir, "", "a folder of real meshes, copied up to the sizes");
  add_whole_number(app, "--runs", args.runs, 1, 100000, "queries timed per size");
  add_setting_flags(app, args.settings);
  return app.parse_line(argc, argv);
}

int run_bench_ranking(const BenchRankingArguments& args) {
  const CollectionSettings settings = settings_with(args.settings);
  const auto real = real_chart_sets(args.dir, settings.analysis);
  if (real.empty()) {
    std::fprintf(stderr, "reebdex: no mesh in %s could be analysed\n", args.dir.c_str());
    return 1;
  }
  const int runs = args.runs;
  std::printf("| models | 1 thread (ms) | %d threads (ms) |\n|---:|---:|---:|\n", worker_count(0));
  for (std::size_t n : {std::size_t(106), std::size_t(1000), std::size_t(10000)}) {
    const auto models = collection(real, n);
    const ChartSet& query = real[real.size() / 2];
    std::printf("| %zu | %.3f | %.3f |\n", n, median_ms(query, models, settings.distance, 1, runs),
                median_ms(query, models, settings.distance, 0, runs));
  }
  std::printf("median of %d queries, top 10 with their matches, query charts already computed\n",
              runs);
  return 0;
}

}  // namespace

int run_bench_ranking_command(int argc, char** argv) {
  BenchRankingArguments args;
  if (auto exit_code = parse_bench_ranking_arguments(argc, argv, args)) return *exit_code;
  return run_bench_ranking(args);
}

}  // namespace reebdex
