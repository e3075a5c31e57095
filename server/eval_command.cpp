// `reebdex eval DIR --labels labels.csv`: leave-one-out retrieval quality (docs/matching.md,
// Retrieval metrics) of the method and of the paper's baselines (docs/matching.md, Baselines) on a
// labelled set, in the paper's table format.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "api/json_text.h"
#include "core/base/parallel_for.h"
#include "core/drawing/precision_recall_svg.h"
#include "core/evaluation/part_cutting.h"
#include "core/evaluation/retrieval_metrics.h"
#include "core/matching/chart_set.h"
#include "core/matching/ranking.h"
#include "core/matching/spherical_harmonic_distance.h"
#include "core/matching/term_agreement.h"
#include "core/pipeline/analysis_chart_set.h"
#include "core/pipeline/mesh_analysis.h"
#include "core/signatures/d2_distribution.h"
#include "core/signatures/spherical_harmonic_descriptor.h"
#include "server/command_app.h"
#include "server/commands.h"
#include "server/csv_text.h"
#include "server/labels_csv.h"
#include "server/progress_bar.h"
#include "server/setting_flags.h"

namespace reebdex {
namespace {

// What `reebdex eval` was asked to evaluate and write.
struct EvalArguments {
  std::string dir, labels;
  std::string parts;  // a folder of parts (reebdex cut-parts) to rank instead; empty: none
  std::string mode = "global";       // with parts: global, or partial beside global
  std::vector<std::string> methods;  // kMethods
  std::string matrix, plot;          // files to write; empty: none
  bool json = false;
  int threads = 0;  // 0: one per core
  SettingTexts settings;
};

// What each model contributes to every method.
struct EvaluatedModel {
  std::string file, label;
  ChartSet charts;
  D2Histogram d2{};
  std::vector<double> spectrum;       // laplace_beltrami_spectrum
  int vertices = 0;                   // as analysed (after repairs, simplification or a wrap)
  double analysis_ms = 0;             // read, clean and signature, on one of the eval's threads
  std::vector<Repair> repairs;        // what was done to the file's mesh to analyse it
  std::optional<WrapDeviation> wrap;  // when the wrap was analysed, relative to the diagonal
  // The spherical harmonic descriptor of the analysed mesh (the baseline `shd`; empty if it
  // failed, and the model then ranks last under it).
  std::vector<float> harmonics{};
};

struct MethodResult {
  std::string name;
  nlohmann::json weights;         // fused: the weights it ranked with, and where they came from
  std::vector<double> distances;  // n x n
  RetrievalEvaluation evaluation;
};

std::vector<EvaluatedModel> analyse_collection(const std::string& dir,
                                               const std::map<std::string, std::string>& labels,
                                               const AnalysisOptions& options, SampleScale scale,
                                               int threads, std::vector<std::string>& failures,
                                               bool harmonics = false) {
  std::vector<std::pair<std::string, std::string>> entries(labels.begin(), labels.end());
  std::vector<std::optional<EvaluatedModel>> slots(entries.size());
  std::mutex mutex;
  std::size_t done = 0;
  ProgressBar progress("signatures", entries.size());
  parallel_for(entries.size(), threads, [&](std::size_t i) {
    const auto& [file, label] = entries[i];
    auto analysis = analyse_mesh_file(dir + "/" + file, options);
    std::optional<EvaluatedModel> model;
    std::string failure;
    if (analysis) {
      model = EvaluatedModel{file,
                             label,
                             analysis_chart_set(*analysis, scale),
                             d2_distribution(analysis->clean.mesh),
                             analysis->spectrum,
                             analysis->clean.mesh.vertex_count(),
                             analysis->total_ms(),
                             analysis->clean.repairs,
                             analysis->wrap};
      // The shd baseline's descriptor, only when it is scored: 1 to 4 ms a model.
      if (harmonics)
        if (auto descriptor = spherical_harmonic_descriptor(analysis->clean.mesh))
          model->harmonics = std::move(*descriptor);
    } else {
      failure = file + ": " + analysis.error().code + ": " + analysis.error().message;
    }
    std::lock_guard<std::mutex> lock(mutex);
    slots[i] = std::move(model);
    if (!failure.empty()) failures.push_back(failure);
    progress.advance(++done);
  });
  progress.finish();
  std::sort(failures.begin(), failures.end());  // threads finish in any order
  std::vector<EvaluatedModel> models;
  for (auto& slot : slots)
    if (slot) models.push_back(std::move(*slot));
  return models;
}

std::vector<double> chart_matrix(const std::vector<EvaluatedModel>& models,
                                 const ModelDistanceOptions& options, int threads) {
  const std::size_t n = models.size();
  std::vector<ChartSet> sets;
  for (const auto& m : models) sets.push_back(m.charts);
  std::vector<double> d(n * n);
  parallel_for(n, threads, [&](std::size_t i) {
    const std::vector<double> row = distances_to_all(sets[i], sets, options, 1);
    std::copy(row.begin(), row.end(), d.begin() + i * n);
  });
  return d;
}

std::vector<double> d2_matrix(const std::vector<EvaluatedModel>& models) {
  const std::size_t n = models.size();
  std::vector<double> d(n * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) d[i * n + j] = d2_distance(models[i].d2, models[j].d2);
  return d;
}

// The fused ranking's rigid weight: the collection's own under ranking auto, from the agreement
// of the evaluated models' terms as the daemon measures a collection's; else the setting's.
double fused_rigid_weight(const std::vector<EvaluatedModel>& models,
                          const CollectionSettings& settings, int threads, nlohmann::json& out) {
  if (!settings.automatic_rigid_weight) {
    out["rigid_weight"] = settings.distance.rigid_weight;
    return settings.distance.rigid_weight;
  }
  std::vector<const ChartSet*> sample;
  for (std::size_t i : agreement_sample(models.size())) sample.push_back(&models[i].charts);
  const TermAgreement agreement = term_agreement(sample, settings.distance, threads);
  const double weight = automatic_rigid_weight(agreement);
  out = {{"rigid_weight", weight},
         {"agreement",
          {{"intrinsic", agreement.intrinsic},
           {"extrinsic", agreement.extrinsic},
           {"models", agreement.models}}}};
  return weight;
}

std::vector<double> harmonics_matrix(const std::vector<EvaluatedModel>& models) {
  const std::size_t n = models.size();
  std::vector<double> d(n * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      d[i * n + j] = spherical_harmonic_distance(models[i].harmonics, models[j].harmonics);
  return d;
}

std::string percent(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f %%", 100 * x);
  return b;
}

void print_scores_row(const std::string& name, const RetrievalScores& s) {
  std::printf("| %s | %s | %s | %s | %s | %s |\n", name.c_str(),
              percent(s.nearest_neighbour).c_str(), percent(s.first_tier).c_str(),
              percent(s.second_tier).c_str(), percent(s.e_measure).c_str(), percent(s.dcg).c_str());
}

void print_report(const std::vector<MethodResult>& results,
                  const std::vector<std::string>& failures, std::size_t models) {
  std::printf("%zu models evaluated, %zu failed\n\n", models, failures.size());
  for (const auto& f : failures) std::printf("  failed: %s\n", f.c_str());
  std::printf(
      "| method | NN | 1st tier | 2nd tier | E-measure | DCG |\n|---|---:|---:|---:|---:|---:|\n");
  for (const auto& r : results) print_scores_row(r.name, r.evaluation.mean);
  for (const auto& r : results)
    if (!r.weights.is_null())
      std::printf("\n%s weights: %s\n", r.name.c_str(), r.weights.dump().c_str());
  const RetrievalEvaluation& first = results.front().evaluation;
  std::printf(
      "\nper class (%s):\n\n| class | models | NN | 1st tier | 2nd tier | E-measure | DCG |\n"
      "|---|---:|---:|---:|---:|---:|---:|\n",
      results.front().name.c_str());
  for (const auto& c : first.per_class) {
    std::printf("| %s | %d ", c.label.c_str(), c.size);
    const auto& s = c.scores;
    std::printf("| %s | %s | %s | %s | %s |\n", percent(s.nearest_neighbour).c_str(),
                percent(s.first_tier).c_str(), percent(s.second_tier).c_str(),
                percent(s.e_measure).c_str(), percent(s.dcg).c_str());
  }
  std::printf("\nmost frequent wrong first results (%s):\n", results.front().name.c_str());
  int shown = 0;
  for (const auto& c : first.confusions) {
    if (shown++ == 10) break;
    std::printf("  %s -> %s: %d\n", c.query_label.c_str(), c.result_label.c_str(), c.count);
  }
  if (first.confusions.empty()) std::printf("  none\n");
}

nlohmann::json scores_json(const RetrievalScores& s) {
  return {{"nn", s.nearest_neighbour},
          {"first_tier", s.first_tier},
          {"second_tier", s.second_tier},
          {"e_measure", s.e_measure},
          {"dcg", s.dcg}};
}

// One entry a model: what was analysed and what was done to its file to get there.
nlohmann::json analyses_json(const std::vector<EvaluatedModel>& models) {
  nlohmann::json out = nlohmann::json::array();
  for (const EvaluatedModel& m : models) {
    nlohmann::json repairs = nlohmann::json::array();
    for (const Repair& r : m.repairs)
      repairs.push_back({{"kind", r.kind}, {"count", r.count}, {"message", r.message}});
    nlohmann::json entry = {{"file", m.file},         {"label", m.label},
                            {"vertices", m.vertices}, {"analysis_ms", m.analysis_ms},
                            {"repairs", repairs},     {"spectrum", m.spectrum}};
    if (m.wrap)
      entry["wrap_deviation"] = {{"wrap_to_input_max", m.wrap->wrap_to_input_max},
                                 {"wrap_to_input_mean", m.wrap->wrap_to_input_mean},
                                 {"input_to_wrap_max", m.wrap->input_to_wrap_max},
                                 {"input_to_wrap_mean", m.wrap->input_to_wrap_mean}};
    out.push_back(std::move(entry));
  }
  return out;
}

nlohmann::json report_json(const std::vector<MethodResult>& results,
                           const std::vector<std::string>& failures,
                           const std::vector<EvaluatedModel>& models) {
  nlohmann::json methods = nlohmann::json::array();
  for (const auto& r : results) {
    nlohmann::json classes = nlohmann::json::array(), confusions = nlohmann::json::array(),
                   curve = nlohmann::json::array();
    for (const auto& c : r.evaluation.per_class)
      classes.push_back({{"label", c.label}, {"size", c.size}, {"scores", scores_json(c.scores)}});
    for (const auto& c : r.evaluation.confusions)
      confusions.push_back(
          {{"query", c.query_label}, {"first_result", c.result_label}, {"count", c.count}});
    for (const auto& p : r.evaluation.precision_recall)
      curve.push_back({{"recall", p.recall}, {"precision", p.precision}});
    methods.push_back({{"method", r.name},
                       {"weights", r.weights},
                       {"scores", scores_json(r.evaluation.mean)},
                       {"per_class", classes},
                       {"wrong_first_results", confusions},
                       {"precision_recall", curve}});
  }
  return {{"models", models.size()},
          {"failures", failures},
          {"methods", methods},
          {"analyses", analyses_json(models)}};
}

// RFC 4180 CSV: a file name or label holding a comma, a quote or a line end is quoted.
bool write_matrix_csv(const std::string& path, const std::vector<EvaluatedModel>& models,
                      const std::vector<double>& d) {
  std::ofstream out(path);
  out << "file,label";
  for (const auto& m : models) out << ',' << csv_field(m.file);
  out << '\n';
  out.precision(9);
  const std::size_t n = models.size();
  for (std::size_t i = 0; i < n; ++i) {
    out << csv_field(models[i].file) << ',' << csv_field(models[i].label);
    for (std::size_t j = 0; j < n; ++j) out << ',' << d[i * n + j];
    out << '\n';
  }
  return bool(out);
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) out.push_back(item);
  return out;
}

// Every method eval knows, in the order `--method all` reports them.
const std::vector<std::string> kMethods = {"fused", "rcu", "spectral", "rigid", "hba", "d2", "shd"};

std::string method_title(const std::string& method) {
  if (method == "rcu" || method == "hba" || method == "d2" || method == "shd") {
    std::string upper = method;
    for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
    return upper;
  }
  return method;
}

// Ranking parts (docs/matching.md, Partial similarity): each part against every model but its
// source (the model whose file stem is the part's name before "-part"), scored by the nearest
// model's class (NN), the share of its class among the first |class| models (first tier) and
// among the first 10 (precision at 10).
struct PartScores {
  double nearest = 0, first_tier = 0, precision_at_10 = 0;
  std::size_t parts = 0;
};

std::string source_stem(const std::string& part) {
  return part.substr(0, part.rfind("-part"));
}

// reebdex cut-parts names part K of a source SOURCE-partK.off and cuts it at
// kPartRadiusFractions[K % 3] of the diameter: its radius in percent.
int cut_percent(const std::string& part) {
  const std::size_t at = part.rfind("-part");
  const int k = at == std::string::npos ? 0 : std::atoi(part.c_str() + at + 5);
  return int(std::lround(100 * kPartRadiusFractions[k % 3]));
}

// Each part's scores, in the parts' order.
std::vector<PartScores> score_each_part(const std::vector<EvaluatedModel>& parts,
                                        const std::vector<EvaluatedModel>& models,
                                        const ModelDistanceOptions& options, int threads) {
  std::vector<ChartSet> sets;
  for (const auto& m : models) sets.push_back(m.charts);
  std::vector<PartScores> each(parts.size());
  parallel_for(parts.size(), threads, [&](std::size_t i) {
    const std::vector<double> d = distances_to_all(parts[i].charts, sets, options, 1);
    std::vector<std::size_t> order;
    std::size_t relevant = 0;
    for (std::size_t j = 0; j < models.size(); ++j) {
      if (std::filesystem::path(models[j].file).stem().string() == source_stem(parts[i].file))
        continue;  // its own source
      order.push_back(j);
      relevant += models[j].label == parts[i].label;
    }
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return d[a] < d[b]; });
    const auto hits = [&](std::size_t k) {
      std::size_t n = 0;
      for (std::size_t r = 0; r < std::min(k, order.size()); ++r)
        n += models[order[r]].label == parts[i].label;
      return double(n);
    };
    each[i] = {hits(1), relevant ? hits(relevant) / double(relevant) : 0, hits(10) / 10, 1};
  });
  return each;
}

// The mean scores of the parts cut at `radius_percent` (0: of every part).
PartScores mean_scores(const std::vector<PartScores>& each,
                       const std::vector<EvaluatedModel>& parts, int radius_percent = 0) {
  std::vector<const PartScores*> chosen;
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (radius_percent == 0 || cut_percent(parts[i].file) == radius_percent)
      chosen.push_back(&each[i]);
  PartScores mean;
  for (const PartScores* p : chosen) {
    mean.nearest += p->nearest / double(chosen.size());
    mean.first_tier += p->first_tier / double(chosen.size());
    mean.precision_at_10 += p->precision_at_10 / double(chosen.size());
  }
  mean.parts = chosen.size();
  return mean;
}

int run_parts_eval(const EvalArguments& args, const std::vector<EvaluatedModel>& models,
                   const CollectionSettings& settings) {
  auto part_labels = read_labels_csv(args.parts + "/labels.csv");
  if (!part_labels)
    return std::fprintf(stderr, "reebdex: %s\n", part_labels.error().message.c_str()), 1;
  std::vector<std::string> failures;
  // In partial mode the parts are analysed as a partial search analyses its query: every cut
  // capped (part_analysis_options); both rows then rank those same analyses.
  const AnalysisOptions analysis =
      args.mode == "partial" ? part_analysis_options(settings.analysis) : settings.analysis;
  const auto parts =
      analyse_collection(args.parts, *part_labels, analysis, sample_scale(settings.distance.metric),
                         args.threads, failures);
  std::printf("%zu parts ranked against %zu models, %zu parts refused\n\n", parts.size(),
              models.size(), failures.size());
  for (const auto& f : failures) std::printf("  refused: %s\n", f.c_str());
  std::printf("| mode | NN | 1st tier | precision at 10 |\n|---|---:|---:|---:|\n");
  std::vector<std::pair<std::string, ModelDistanceOptions>> modes = {{"global", settings.distance}};
  if (args.mode == "partial") {
    modes.emplace_back("partial", partial_options(settings.distance));
    ModelDistanceOptions assignment = partial_options(settings.distance);
    assignment.subgraph = false;
    modes.emplace_back("partial, the plain assignment", assignment);
  }
  std::vector<std::vector<PartScores>> scores;  // per mode, per part
  for (const auto& [name, options] : modes) {
    scores.push_back(score_each_part(parts, models, options, args.threads));
    const PartScores s = mean_scores(scores.back(), parts);
    std::printf("| %s | %s | %s | %s |\n", name.c_str(), percent(s.nearest).c_str(),
                percent(s.first_tier).c_str(), percent(s.precision_at_10).c_str());
  }
  if (args.mode != "partial") return 0;
  std::printf(
      "\n| partial mode, parts cut at | parts | NN | 1st tier | precision at 10 |\n"
      "|---|---:|---:|---:|---:|\n");
  for (int radius : {20, 30, 40}) {
    const PartScores s = mean_scores(scores[1], parts, radius);
    if (s.parts == 0) continue;
    std::printf("| %d %% of the diameter | %zu | %s | %s | %s |\n", radius, s.parts,
                percent(s.nearest).c_str(), percent(s.first_tier).c_str(),
                percent(s.precision_at_10).c_str());
  }
  return 0;
}

std::optional<int> parse_eval_arguments(int argc, char** argv, EvalArguments& args) {
  CommandApp app("eval",
                 "Leave-one-out NN, tiers, E-measure and DCG of the methods on a labelled set.");
  add_required(app, "DIR", args.dir, "", "the folder of the meshes");
  add_required(app, "--labels", args.labels, "labels.csv", "file,class per mesh of DIR");
  std::string methods = "fused";
  app.add_option(
         "--method", methods,
         "fused (the default ranking: Reeb charts, spectrum and panoramic views), rcu (Reeb "
         "charts), "
         "spectral (Laplace-Beltrami spectrum), rigid (panoramic views), hba (chart areas and "
         "f-spans), d2 (shape distribution), shd (spherical harmonics: the candidate the "
         "panoramic views beat), several separated by commas, or all")
      ->capture_default_str()
      ->type_name("fused|rcu|spectral|rigid|hba|d2|shd|all")
      ->check(accepting(
          [](const std::string& text) {
            const auto list = split_list(text);
            if (list.size() == 1 && list[0] == "all") return true;
            for (const auto& m : list)
              if (std::find(kMethods.begin(), kMethods.end(), m) == kMethods.end()) return false;
            return !list.empty();
          },
          "fused, rcu, spectral, rigid, hba, d2, shd (several separated by commas) or all"));
  app.add_option("--matrix", args.matrix, "write the first method's distance matrix")
      ->type_name("OUT.csv");
  app.add_option("--plot", args.plot, "write the methods' precision-recall curves")
      ->type_name("OUT.svg");
  app.add_flag("--json", args.json, "print everything as one JSON object");
  add_whole_number(app, "--threads", args.threads, 0, 1024, "threads (0: one per core)");
  app.add_option("--parts", args.parts,
                 "rank the parts of this folder (reebdex cut-parts: SOURCE-partK.off and "
                 "labels.csv) against DIR's models, each part's source left out")
      ->type_name("PARTS");
  app.add_option("--mode", args.mode,
                 "with --parts: global (the collection's distance), or partial (how well a "
                 "model contains the part) reported beside global")
      ->capture_default_str()
      ->check(CLI::IsMember({"global", "partial"}));
  add_setting_flags(app, args.settings);
  if (auto exit_code = app.parse_line(argc, argv)) return exit_code;
  args.methods = split_list(methods);
  if (args.methods.size() == 1 && args.methods[0] == "all") args.methods = kMethods;
  return std::nullopt;
}

int run_eval(const EvalArguments& args) {
  auto labels = read_labels_csv(args.labels);
  if (!labels) {
    std::fprintf(stderr, "reebdex: %s\n", labels.error().message.c_str());
    return 1;
  }
  const CollectionSettings settings = settings_with(args.settings);
  const int threads = args.threads;
  std::vector<std::string> failures;
  const bool harmonics =
      std::find(args.methods.begin(), args.methods.end(), "shd") != args.methods.end();
  const auto models =
      analyse_collection(args.dir, *labels, settings.analysis,
                         sample_scale(settings.distance.metric), threads, failures, harmonics);
  if (models.size() < 2) {
    std::fprintf(stderr, "reebdex: fewer than two models could be analysed\n");
    return 1;
  }
  if (!args.parts.empty()) return run_parts_eval(args, models, settings);
  std::vector<std::string> model_labels;
  for (const auto& m : models) model_labels.push_back(m.label);

  std::vector<MethodResult> results;
  for (const auto& method : args.methods) {
    MethodResult r;
    r.name = method_title(method);
    if (method == "d2") {
      r.distances = d2_matrix(models);
    } else if (method == "shd") {
      r.distances = harmonics_matrix(models);
    } else {
      // The collection's chart settings and spectral weight, whatever its ranking setting.
      ModelDistanceOptions o = settings.distance;
      o.method = method == "fused"      ? RankingMethod::fused
                 : method == "spectral" ? RankingMethod::spectral
                 : method == "rigid"    ? RankingMethod::rigid
                                        : RankingMethod::rcu;
      if (method == "hba") o.metric = ChartMetric::attributes_l1;
      if (method == "fused") {
        o.rigid_weight = fused_rigid_weight(models, settings, threads, r.weights);
        r.weights["spectral_weight"] = o.spectral_weight;
      }
      r.distances = chart_matrix(models, o, threads);
    }
    auto evaluation = evaluate_retrieval(r.distances, model_labels);
    if (!evaluation) {
      std::fprintf(stderr, "reebdex: %s\n", evaluation.error().message.c_str());
      return 1;
    }
    r.evaluation = std::move(*evaluation);
    results.push_back(std::move(r));
  }

  if (!args.matrix.empty() && !write_matrix_csv(args.matrix, models, results.front().distances)) {
    std::fprintf(stderr, "reebdex: cannot write %s\n", args.matrix.c_str());
    return 1;
  }
  if (!args.plot.empty()) {
    std::vector<std::pair<std::string, std::vector<PrecisionRecallPoint>>> curves;
    for (const auto& r : results) curves.emplace_back(r.name, r.evaluation.precision_recall);
    std::ofstream(args.plot) << precision_recall_svg(curves, "precision-recall, " + args.labels);
  }
  if (args.json)
    std::cout << json_text(report_json(results, failures, models), 2) << '\n';
  else
    print_report(results, failures, models.size());
  return 0;
}

}  // namespace

int run_eval_command(int argc, char** argv) {
  EvalArguments args;
  if (auto exit_code = parse_eval_arguments(argc, argv, args)) return *exit_code;
  return run_eval(args);
}

}  // namespace reebdex
