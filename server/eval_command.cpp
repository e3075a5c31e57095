// `reebdex eval DIR --labels labels.csv`: leave-one-out retrieval quality (docs/matching.md,
// Retrieval metrics) of the method and of the paper's baselines (docs/matching.md, Baselines) on a
// labelled set, in the paper's table format.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "core/base/parallel_for.h"
#include "core/drawing/precision_recall_svg.h"
#include "core/evaluation/retrieval_metrics.h"
#include "core/matching/chart_set.h"
#include "core/matching/ranking.h"
#include "core/pipeline/mesh_analysis.h"
#include "core/signatures/d2_distribution.h"
#include "server/analysis_options.h"
#include "server/command_line.h"
#include "server/commands.h"
#include "server/labels_csv.h"
#include "server/matching_options.h"
#include "server/progress_bar.h"

namespace reebdex {
namespace {

// What each model contributes to every method.
struct EvaluatedModel {
  std::string file, label;
  ChartSet charts;
  D2Histogram d2{};
};

struct MethodResult {
  std::string name;
  std::vector<double> distances;  // n x n
  RetrievalEvaluation evaluation;
};

std::vector<EvaluatedModel> analyse_collection(const std::string& dir,
                                               const std::map<std::string, std::string>& labels,
                                               const AnalysisOptions& options, int threads,
                                               std::vector<std::string>& failures) {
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
      model = EvaluatedModel{file, label, chart_set(analysis->signature),
                             d2_distribution(analysis->clean.mesh)};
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

nlohmann::json report_json(const std::vector<MethodResult>& results,
                           const std::vector<std::string>& failures, std::size_t models) {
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
                       {"scores", scores_json(r.evaluation.mean)},
                       {"per_class", classes},
                       {"wrong_first_results", confusions},
                       {"precision_recall", curve}});
  }
  return {{"models", models}, {"failures", failures}, {"methods", methods}};
}

bool write_matrix_csv(const std::string& path, const std::vector<EvaluatedModel>& models,
                      const std::vector<double>& d) {
  std::ofstream out(path);
  out << "file,label";
  for (const auto& m : models) out << ',' << m.file;
  out << '\n';
  out.precision(9);
  const std::size_t n = models.size();
  for (std::size_t i = 0; i < n; ++i) {
    out << models[i].file << ',' << models[i].label;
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

}  // namespace

int run_eval_command(int argc, char** argv) {
  const CommandLine line(argc, argv, 2, {"json", "no-area-weight", "normalise", "split-disks"});
  const auto labels_path = line.value("labels");
  if (!line.problem().empty() || line.positional().size() != 1 || !labels_path) {
    std::fprintf(stderr,
                 "usage: reebdex eval DIR --labels labels.csv [--method rcu|hba|d2|all] "
                 "[--matrix OUT.csv] [--plot pr.svg] [--json] [--threads N]\n");
    return 2;
  }
  auto labels = read_labels_csv(*labels_path);
  if (!labels) {
    std::fprintf(stderr, "reebdex: %s\n", labels.error().message.c_str());
    return 1;
  }
  std::vector<std::string> methods = split_list(line.value("method").value_or("rcu"));
  if (methods.size() == 1 && methods[0] == "all") methods = {"rcu", "hba", "d2"};
  for (const auto& m : methods)
    if (m != "rcu" && m != "hba" && m != "d2") {
      std::fprintf(stderr, "reebdex: unknown method '%s' (rcu, hba, d2 or all)\n", m.c_str());
      return 2;
    }
  auto matching = matching_options(line);
  if (!matching) {
    std::fprintf(stderr, "reebdex: %s\n", matching.error().message.c_str());
    return 2;
  }
  const int threads = int(line.number("threads", 0));
  std::vector<std::string> failures;
  const auto models =
      analyse_collection(line.positional()[0], *labels, analysis_options(line), threads, failures);
  if (models.size() < 2) {
    std::fprintf(stderr, "reebdex: fewer than two models could be analysed\n");
    return 1;
  }
  std::vector<std::string> model_labels;
  for (const auto& m : models) model_labels.push_back(m.label);

  std::vector<MethodResult> results;
  for (const auto& method : methods) {
    MethodResult r;
    r.name = method == "rcu" ? "RCU" : method == "hba" ? "HBA" : "D2";
    if (method == "d2") {
      r.distances = d2_matrix(models);
    } else {
      ModelDistanceOptions o = *matching;
      if (method == "hba") o.metric = ChartMetric::attributes_l1;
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

  if (auto path = line.value("matrix");
      path && !write_matrix_csv(*path, models, results.front().distances)) {
    std::fprintf(stderr, "reebdex: cannot write %s\n", path->c_str());
    return 1;
  }
  if (auto path = line.value("plot")) {
    std::vector<std::pair<std::string, std::vector<PrecisionRecallPoint>>> curves;
    for (const auto& r : results) curves.emplace_back(r.name, r.evaluation.precision_recall);
    std::ofstream(*path) << precision_recall_svg(curves, "precision-recall, " + *labels_path);
  }
  if (line.has("json"))
    std::cout << report_json(results, failures, models.size()).dump(2) << '\n';
  else
    print_report(results, failures, models.size());
  return 0;
}

}  // namespace reebdex
