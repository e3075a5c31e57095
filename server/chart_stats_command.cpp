// `reebdex chart-stats DIR --labels CSV [--persistence a,b,...]`: how many feature points and
// charts each class gets and how stable the chart count is across the poses of a class, for one
// or several persistence thresholds. The measurement behind the default threshold.
#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "core/pipeline/mesh_analysis.h"
#include "server/command_app.h"
#include "server/commands.h"
#include "server/labels_csv.h"
#include "server/setting_flags.h"

namespace reebdex {
namespace {

// What `reebdex chart-stats` was asked to count.
struct ChartStatsArguments {
  std::string dir, labels;
  std::vector<double> thresholds;  // persistence thresholds, one table block each
  SettingTexts settings;           // every setting but persistence
};

struct ClassCounts {
  std::vector<int> features, charts;
};

std::string min_median_max(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return std::to_string(v.front()) + " / " + std::to_string(v[v.size() / 2]) + " / " +
         std::to_string(v.back());
}

// Share of the class's meshes whose chart count is the class's most frequent one.
double modal_share(const std::vector<int>& v) {
  std::map<int, int> histogram;
  for (int x : v) ++histogram[x];
  int best = 0;
  for (const auto& [count, n] : histogram) best = std::max(best, n);
  return double(best) / v.size();
}

// Mean absolute deviation of the chart count from the class median, relative to the median.
double relative_spread(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  const double median = v[v.size() / 2];
  double sum = 0;
  for (int x : v) sum += std::abs(x - median);
  return sum / v.size() / std::max(1.0, median);
}

// "0.05,0.07" -> {0.05, 0.07}, each a persistence the settings accept; nullopt otherwise.
std::optional<std::vector<double>> persistence_list(const std::string& text) {
  std::vector<double> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) {
    CollectionSettings scratch;
    if (set_setting(scratch, "persistence", item)) return std::nullopt;
    out.push_back(scratch.analysis.signature.persistence_fraction);
  }
  if (out.empty()) return std::nullopt;
  return out;
}

std::optional<int> parse_chart_stats_arguments(int argc, char** argv, ChartStatsArguments& args) {
  CommandApp app("chart-stats",
                 "Feature points and charts per class, and their stability across poses.");
  add_required(app, "DIR", args.dir, "", "the folder of the meshes");
  add_required(app, "--labels", args.labels, "labels.csv", "file,class per mesh of DIR");
  std::string thresholds = setting_text(CollectionSettings{}, "persistence");
  app.add_option("--persistence", thresholds,
                 "persistence thresholds to compare, separated by commas (see signature --help)")
      ->capture_default_str()
      ->type_name("F,F,...")
      ->check(accepting([](const std::string& text) { return bool(persistence_list(text)); },
                        "persistence thresholds (each above 0 and at most 1) separated by commas"));
  add_setting_flags(app, args.settings, {"persistence"});
  if (auto exit_code = app.parse_line(argc, argv)) return exit_code;
  args.thresholds = *persistence_list(thresholds);
  return std::nullopt;
}

int run_chart_stats(const ChartStatsArguments& args) {
  auto labels = read_labels_csv(args.labels);
  if (!labels) {
    std::fprintf(stderr, "reebdex: %s\n", labels.error().message.c_str());
    return 1;
  }
  AnalysisOptions options = settings_with(args.settings).analysis;

  std::printf(
      "| persistence | class | meshes | feature points (min / median / max) | charts (min / "
      "median / max) | modal chart count share | chart count spread "
      "|\n|---|---|---:|---|---|---:|---:|\n");
  for (double threshold : args.thresholds) {
    options.signature.persistence_fraction = threshold;
    std::map<std::string, ClassCounts> classes;
    int failures = 0;
    for (const auto& [file, label] : *labels) {
      auto a = analyse_mesh_file(args.dir + "/" + file, options);
      if (!a) {
        std::fprintf(stderr, "%s: %s\n", file.c_str(), a.error().message.c_str());
        ++failures;
        continue;
      }
      classes[label].features.push_back(int(a->signature.feature_points.vertices.size()));
      classes[label].charts.push_back(int(a->signature.charts.size()));
    }
    double share = 0, spread = 0;
    for (const auto& [label, c] : classes) {
      std::printf("| %.3f | %s | %zu | %s | %s | %.0f %% | %.2f |\n", threshold, label.c_str(),
                  c.charts.size(), min_median_max(c.features).c_str(),
                  min_median_max(c.charts).c_str(), 100 * modal_share(c.charts),
                  relative_spread(c.charts));
      share += modal_share(c.charts) / classes.size();
      spread += relative_spread(c.charts) / classes.size();
    }
    std::printf("| %.3f | **all (class mean)** | %d failed | | | %.0f %% | %.2f |\n", threshold,
                failures, 100 * share, spread);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int run_chart_stats_command(int argc, char** argv) {
  ChartStatsArguments args;
  if (auto exit_code = parse_chart_stats_arguments(argc, argv, args)) return *exit_code;
  return run_chart_stats(args);
}

}  // namespace reebdex
