// `reebdex bench-ranking DIR [--models N,N,...]`: how long ranking takes once the query's charts
// exist, against collections of 106 models (the paper's benchmark size) up to 10,000 or more
// (real signatures, copied with each sample perturbed by up to 5 %; the queries are the real ones,
// none of them in the fill), pruned (core/matching/ranking.h) and exhaustive, on one thread and on
// all cores, with the share of models the pruned ranking matched in full.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <random>

#include "core/base/parallel_for.h"
#include "core/matching/chart_set.h"
#include "core/matching/distance_bound.h"
#include "core/matching/match_mode.h"
#include "core/matching/ranking.h"
#include "core/matching/summary_bound.h"
#include "core/pipeline/analysis_chart_set.h"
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
  std::vector<std::size_t> models = {106, 1000, 10000};
  int check = 0;      // queries whose pruned answer is compared with the exhaustive one, per size
  std::string parts;  // a folder of parts: they are the queries, ranked in partial mode
  bool pruned_only = false;
  std::string queries;  // a folder of meshes to query with instead of the real sets themselves
  SettingTexts settings;
};

std::vector<ChartSet> real_chart_sets(const std::string& dir, const AnalysisOptions& options) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<std::optional<ChartSet>> sets(files.size());
  parallel_for(files.size(), 0, [&](std::size_t i) {
    if (auto a = analyse_mesh_file(files[i], options))
      sets[i] = analysis_chart_set(*a, SampleScale::linear);
  });
  std::vector<ChartSet> out;
  for (auto& s : sets)
    if (s) out.push_back(std::move(*s));
  return out;
}

// The set with its linear samples, each times factor(), made again in `scale`.
template <class Factor>
ChartSet rescaled(ChartSet s, SampleScale scale, Factor&& factor) {
  for (auto* charts : {&s.disks, &s.annuli})
    for (ChartDescriptor& c : *charts) {
      Signature samples = c.samples.values();
      for (float& x : samples) x *= factor();
      // Only the samples (and their blocks) change: nodes and cut marks stay the chart's.
      const ChartDescriptor fresh =
          chart_descriptor(c.chart_id, c.area_ratio, c.f_span_ratio, samples, scale);
      c.samples = fresh.samples;
      c.blocks = fresh.blocks;
    }
  return s;
}

// The real sets (linear samples) in the metric's scale: the queries.
std::vector<ChartSet> queries(const std::vector<ChartSet>& real, SampleScale scale) {
  std::vector<ChartSet> out;
  for (const ChartSet& s : real) out.push_back(rescaled(s, scale, [] { return 1.0f; }));
  return out;
}

// n models, perturbed copies of the real ones (so no query is in the fill).
std::vector<ChartSet> collection(const std::vector<ChartSet>& real, std::size_t n,
                                 SampleScale scale, unsigned seed = 42) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> noise(0.95f, 1.05f);
  std::vector<ChartSet> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(rescaled(real[i % real.size()], scale, [&] { return noise(rng); }));
  return out;
}

struct RankingTimes {
  double ms = 0;
  // Shares of the models given the full assignment (pruned only): median, least and most.
  double refined = 0, least_refined = 0, most_refined = 0;
  double bounded = 0;    // median share past the summary bound, given DistanceBound's
  double at_once = 0;    // median share matched at once (of all the models)
  double unbounded = 0;  // median share of them matched without a block bound (of all the models)
};

// Median over `runs` queries, taken in turn from the real sets: top 10 with their matches.
RankingTimes median_ms(const std::vector<ChartSet>& queries, const ChartSetPages& models,
                       const ModelDistanceOptions& options, int threads, int runs, bool pruned) {
  std::vector<double> ms, refined, bounded, at_once, unbounded;
  for (int r = 0; r < runs; ++r) {
    const ChartSet& query = queries[std::size_t(r) % queries.size()];
    RankingWork work;
    const auto start = std::chrono::steady_clock::now();
    const auto ranked = pruned ? rank_models(query, models, 10, options, threads, &work)
                               : rank_models_exhaustive(query, models, 10, options, threads);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
    // Shares of the ranked models; with none ranked, every model counts as refined and bounded.
    const auto share = [&](std::size_t count, double none) {
      return work.models ? double(count) / double(work.models) : none;
    };
    refined.push_back(share(work.refined, 1));
    bounded.push_back(share(work.past_summary, 1));
    at_once.push_back(share(work.matched_at_once, 0));
    unbounded.push_back(share(work.unbounded, 0));
    if (ranked.empty()) return {-1, 0, 0, 0, 0, 0, 0};
  }
  const auto median = [](std::vector<double>& values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
  };
  const double refined_median = median(refined);  // sorts refined: front and back follow
  return {median(ms),      refined_median,  refined.front(),  refined.back(),
          median(bounded), median(at_once), median(unbounded)};
}

// The first stage alone over every page, one thread: Highway's kernel against the same bound in
// plain loops (what the compiler vectorises by itself), median ms over the queries.
std::pair<double, double> first_stage_ms(const std::vector<ChartSet>& queries,
                                         const ChartSetPages& models,
                                         const ModelDistanceOptions& options, int runs) {
  std::vector<double> simd, plain;
  std::vector<float> out(models.size());
  for (int r = 0; r < runs; ++r) {
    // The fill's pages share one set of pivots (SummarisedChartSets).
    const ChartSet& query = queries[std::size_t(r) % queries.size()];
    const SummaryQuery q =
        with_pivots(summary_query(query, options), query,
                    models.page_count() ? models.page(0).summary->pivots() : nullptr);
    for (bool highway : {true, false}) {
      const auto start = std::chrono::steady_clock::now();
      for (std::size_t p = 0; p < models.page_count(); ++p) {
        const std::span<float> page(out.data() + models.page_start(p), models.page(p).sets.size());
        if (highway) {
          summary_log_bounds(q, *models.page(p).summary, page);
        } else {
          summary_log_bounds_plain(q, *models.page(p).summary, page);
        }
      }
      (highway ? simd : plain)
          .push_back(
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                  .count());
    }
  }
  std::sort(simd.begin(), simd.end());
  std::sort(plain.begin(), plain.end());
  return {simd[simd.size() / 2], plain[plain.size() / 2]};
}

// What a model past the summary costs the first query on one thread, part by part, in µs: its
// spectral and rigid terms, its block bound and the match of its charts (each given the terms).
struct PartCosts {
  double terms = 0, bound = 0, match = 0;
};

// Over the first `count` models, `passes` times: 256 models stay in cache, 100,000 do not.
PartCosts part_costs(const ChartSet& query, const ChartSetPages& models,
                     const ModelDistanceOptions& options, std::size_t count, int passes) {
  count = std::min(count, models.size());
  DistanceBound bound_of(options);
  ModelMatcher matcher(options);
  double sink = 0;
  const auto us = [&](const auto& part) {
    const auto start = std::chrono::steady_clock::now();
    for (int p = 0; p < passes; ++p)
      for (std::size_t i = 0; i < count; ++i) sink += part(models[i]);
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
               .count() /
           double(std::max<std::size_t>(count, 1) * std::size_t(passes));
  };
  PartCosts out;
  out.terms = us([&](const ChartSet& m) {
    const ShapeTerms t = shape_terms(query, m, options);
    return t.spectral + t.rigid;
  });
  out.bound = us([&](const ChartSet& m) { return bound_of(query, m, ShapeTerms{}); });
  out.match = us([&](const ChartSet& m) { return matcher.distance(query, m, ShapeTerms{}); });
  if (std::isnan(sink)) std::fprintf(stderr, "reebdex: a part cost was not a number\n");
  return out;
}

void print_part_costs(std::size_t n, const ChartSet& query, const ChartSetPages& models,
                      const ModelDistanceOptions& options) {
  const PartCosts cached = part_costs(query, models, options, 256, 200),
                  memory = part_costs(query, models, options, 100000, 1);
  std::printf(
      "%zu models: a model past the summary, one thread: spectral and rigid terms %.2f us, block "
      "bound %.2f us, charts matched %.2f us in cache (256 models); %.2f, %.2f, %.2f us from "
      "memory (%zu models)\n",
      n, cached.terms, cached.bound, cached.match, memory.terms, memory.bound, memory.match,
      std::min<std::size_t>(100000, models.size()));
}

// `queries` perturbed copies of the real sets (a seed of their own: none is in the fill), each
// ranked pruned and exhaustively: the count whose top 10 differ in an id or a distance.
int mismatches(const std::vector<ChartSet>& real, const ChartSetPages& models,
               const ModelDistanceOptions& options, int queries) {
  int differ = 0;
  for (const ChartSet& query :
       collection(real, std::size_t(queries), sample_scale(options.metric), 7)) {
    const auto pruned = rank_models(query, models, 10, options, 0);
    const auto exhaustive = rank_models_exhaustive(query, models, 10, options, 0);
    bool same = pruned.size() == exhaustive.size();
    for (std::size_t r = 0; same && r < pruned.size(); ++r)
      same = pruned[r].index == exhaustive[r].index && pruned[r].distance == exhaustive[r].distance;
    differ += !same;
  }
  return differ;
}

// The sub-graph matching's cost per model as the part's chart count grows: every part against
// the real models once each on one thread, the median over the parts of each count (of all the
// query's charts, before those over its cut are left out).
void print_cost_by_chart_count(const std::vector<ChartSet>& parts,
                               const std::vector<ChartSet>& real,
                               const ModelDistanceOptions& options) {
  const SampleScale scale = sample_scale(options.metric);
  const auto models = queries(real, scale);
  std::map<std::size_t, std::vector<double>> by_count;
  for (const ChartSet& part : queries(parts, scale)) {
    ModelMatcher matcher(options);
    constexpr int kRounds = 20;
    const auto start = std::chrono::steady_clock::now();
    double sink = 0;
    for (int r = 0; r < kRounds; ++r)
      for (const ChartSet& m : models) sink += matcher.distance(part, m);
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count() /
        double(kRounds * models.size());
    if (sink >= 0) by_count[part.size()].push_back(us);
  }
  std::size_t model_charts = 0;
  for (const ChartSet& m : models) model_charts += m.size();
  std::printf(
      "\nsub-graph matching, one part against one model (models of %.1f charts on average), one "
      "thread:\n\n| part's charts | parts | median µs a model |\n|---:|---:|---:|\n",
      double(model_charts) / double(models.size()));
  for (auto& [count, us] : by_count) {
    std::sort(us.begin(), us.end());
    std::printf("| %zu | %zu | %.2f |\n", count, us.size(), us[us.size() / 2]);
  }
}

std::optional<int> parse_bench_ranking_arguments(int argc, char** argv,
                                                 BenchRankingArguments& args) {
  CommandApp app("bench-ranking", "Ranking time against 106, 1,000 and 10,000 models.");
  add_required(app, "DIR", args.dir, "", "a folder of real meshes, copied up to the sizes");
  add_whole_number(app, "--runs", args.runs, 1, 100000, "queries timed per size");
  app.add_option("--models", args.models, "collection sizes")
      ->delimiter(',')
      ->check(CLI::Range(std::size_t(1), std::size_t(10'000'000)))
      ->type_name("N,N,...")
      ->capture_default_str();
  add_whole_number(app, "--check", args.check, 0, 1'000'000,
                   "queries per size whose pruned answer is compared with the exhaustive one");
  app.add_option("--parts", args.parts,
                 "a folder of parts (reebdex cut-parts): they are the queries, analysed as parts "
                 "and ranked in partial mode")
      ->check(CLI::ExistingDirectory);
  app.add_option("--queries", args.queries,
                 "a folder of meshes queried instead of the fill's own sources (as bench-http "
                 "queries michael3, not among its sources)")
      ->check(CLI::ExistingDirectory);
  app.add_flag("--pruned-only", args.pruned_only,
               "time the pruned ranking only (the exhaustive columns print 0)");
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
  const auto parts = args.parts.empty()
                         ? std::vector<ChartSet>{}
                         : real_chart_sets(args.parts, part_analysis_options(settings.analysis));
  if (!args.parts.empty() && parts.empty()) {
    std::fprintf(stderr, "reebdex: no part in %s could be analysed\n", args.parts.c_str());
    return 1;
  }
  const auto queried = args.queries.empty() ? std::vector<ChartSet>{}
                                            : real_chart_sets(args.queries, settings.analysis);
  const ModelDistanceOptions o =
      args.parts.empty() ? settings.distance : mode_distance(MatchMode::partial, settings.distance);
  const int runs = args.runs, cores = worker_count(0);
  int failed = 0;
  std::printf(
      "| models | exhaustive, 1 thread | exhaustive, %d | pruned, 1 thread | pruned, %d | "
      "past the summary | refined: median (least-most) | of them matched at once | of those, "
      "without a block bound (share of all) |\n"
      "|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
      cores, cores);
  for (std::size_t n : args.models) {
    const SummarisedChartSets fill(collection(real, n, sample_scale(o.metric)));
    const ChartSetPages models = fill.pages();
    const auto asked = queries(!parts.empty()     ? parts
                               : !queried.empty() ? queried
                                                  : real,
                               sample_scale(o.metric));
    // The exhaustive scan takes seconds a query at a million models: --pruned-only skips it.
    const RankingTimes e1 = args.pruned_only ? RankingTimes{}
                                             : median_ms(asked, models, o, 1, runs, false),
                       en = args.pruned_only ? RankingTimes{}
                                             : median_ms(asked, models, o, 0, runs, false),
                       p1 = median_ms(asked, models, o, 1, runs, true),
                       pn = median_ms(asked, models, o, 0, runs, true);
    std::printf(
        "| %zu | %.3f ms | %.3f ms | %.3f ms | %.3f ms | %.2f %% | %.2f %% (%.2f-%.2f) | %.2f %% "
        "| %.2f %% |\n",
        n, e1.ms, en.ms, p1.ms, pn.ms, 100 * pn.bounded, 100 * pn.refined, 100 * pn.least_refined,
        100 * pn.most_refined, 100 * pn.at_once, 100 * pn.unbounded);
    const auto [simd, plain] = first_stage_ms(asked, models, o, runs);
    std::printf(
        "%zu models: first stage alone, one thread: %.2f ms (Highway, %s), %.2f ms (plain "
        "loops)\n",
        n, simd, summary_bound_target(), plain);
    print_part_costs(n, asked.front(), models, o);
    if (args.check > 0) {
      const int differ = mismatches(real, models, o, args.check);
      std::printf("%zu models: %d of %d queries ranked differently by the pruned ranking\n", n,
                  differ, args.check);
      failed += differ;
    }
  }
  std::printf(
      "median of %d queries (the %s in turn), top 10 with their matches, query charts already "
      "computed\n",
      runs, parts.empty() ? "real sets" : "parts, partial mode,");
  if (!parts.empty()) print_cost_by_chart_count(parts, real, o);
  return failed == 0 ? 0 : 1;
}

}  // namespace

int run_bench_ranking_command(int argc, char** argv) {
  BenchRankingArguments args;
  if (auto exit_code = parse_bench_ranking_arguments(argc, argv, args)) return *exit_code;
  return run_bench_ranking(args);
}

}  // namespace reebdex
