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
#include "server/analysis_options.h"
#include "server/command_line.h"
#include "server/commands.h"
#include "server/matching_options.h"

namespace reebdex {
namespace {

std::vector<ChartSet> real_chart_sets(const std::string& dir, const AnalysisOptions& options) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<std::optional<ChartSet>> sets(files.size());
  parallel_for(files.size(), 0, [&](std::size_t i) {
    if (auto a = analyse_mesh_file(files[i], options)) sets[i] = chart_set(a->signature);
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

}  // namespace

int run_bench_ranking_command(int argc, char** argv) {
  const CommandLine line(argc, argv, 2, {"no-area-weight", "normalise", "split-disks"});
  if (!line.problem().empty() || line.positional().size() != 1) {
    std::fprintf(stderr, "usage: reebdex bench-ranking DIR [--runs N]\n");
    return 2;
  }
  auto matching = matching_options(line);
  if (!matching) {
    std::fprintf(stderr, "reebdex: %s\n", matching.error().message.c_str());
    return 2;
  }
  const auto real = real_chart_sets(line.positional()[0], analysis_options(line));
  if (real.empty()) {
    std::fprintf(stderr, "reebdex: no mesh in %s could be analysed\n",
                 line.positional()[0].c_str());
    return 1;
  }
  const int runs = std::max(1, int(line.number("runs", 21)));
  std::printf("| models | 1 thread (ms) | %d threads (ms) |\n|---:|---:|---:|\n", worker_count(0));
  for (std::size_t n : {std::size_t(106), std::size_t(1000), std::size_t(10000)}) {
    const auto models = collection(real, n);
    const ChartSet& query = real[real.size() / 2];
    std::printf("| %zu | %.3f | %.3f |\n", n, median_ms(query, models, *matching, 1, runs),
                median_ms(query, models, *matching, 0, runs));
  }
  std::printf("median of %d queries, top 10 with their matches, query charts already computed\n",
              runs);
  return 0;
}

}  // namespace reebdex
