// `reebdex chart-stats DIR --labels CSV [--persistence a,b,...]`: how many feature points and
// charts each class gets and how stable the chart count is across the poses of a class, for one
// or several persistence thresholds. The measurement behind the default threshold.
#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

#include "core/pipeline/mesh_analysis.h"
#include "server/analysis_options.h"
#include "server/command_line.h"
#include "server/commands.h"
#include "server/labels_csv.h"

namespace reebdex {
namespace {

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

std::vector<double> number_list(const std::string& text) {
  std::vector<double> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) out.push_back(std::stod(item));
  return out;
}

}  // namespace

int run_chart_stats_command(int argc, char** argv) {
  const CommandLine line(argc, argv, 2, {});
  const auto labels_path = line.value("labels");
  if (!line.problem().empty() || line.positional().size() != 1 || !labels_path) {
    std::fprintf(stderr,
                 "usage: reebdex chart-stats DIR --labels labels.csv [--persistence a,b,...]\n");
    return 2;
  }
  auto labels = read_labels_csv(*labels_path);
  if (!labels) {
    std::fprintf(stderr, "reebdex: %s\n", labels.error().message.c_str());
    return 1;
  }
  AnalysisOptions options = analysis_options(line);
  std::vector<double> thresholds = {options.signature.persistence_fraction};
  if (auto list = line.value("persistence")) thresholds = number_list(*list);

  std::printf(
      "| persistence | class | meshes | feature points (min / median / max) | charts (min / "
      "median / max) | modal chart count share | chart count spread "
      "|\n|---|---|---:|---|---|---:|---:|\n");
  for (double threshold : thresholds) {
    options.signature.persistence_fraction = threshold;
    std::map<std::string, ClassCounts> classes;
    int failures = 0;
    for (const auto& [file, label] : *labels) {
      auto a = analyse_mesh_file(line.positional()[0] + "/" + file, options);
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

}  // namespace reebdex
