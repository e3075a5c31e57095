#include "core/matching/summary_columns.h"

#include <algorithm>
#include <functional>
#include <limits>

#include "core/signatures/panoramic_views.h"

namespace reebdex {
namespace {

// The mean range of a group without charts: far from every chart, finite so that a product
// with an area of 0 stays 0.
constexpr float kFar = 1e30f;

}  // namespace

float mean_sample(const ChartDescriptor& chart) {
  double sum = 0;
  for (float x : chart.samples) sum += x;
  return float(sum / kSignatureSamples);
}

int panorama_part(int coefficient) {
  const PanoramaOptions o;
  const int columns = o.angular_frequencies + 1;
  const int height = coefficient / columns - o.height_frequencies, angular = coefficient % columns;
  if (height == 0 && angular == 0) return 0;
  return std::abs(height) <= 1 && angular <= 1 ? 1 : 2;
}

SummaryColumns::SummaryColumns(std::span<const ChartSet> sets) : size_(sets.size()) {
  values_.assign(blocks() * summary_column::count * kSummaryLanes, 0.0f);
  // Rows past size() keep zeros: they are computed with the rest of a vector, never ranked.
  for (std::size_t row = 0; row < sets.size(); ++row) add(row, sets[row]);
}

void SummaryColumns::add(std::size_t row, const ChartSet& set) {
  using namespace summary_column;
  const std::size_t eigenvalues_kept =
      std::min<std::size_t>(set.log_spectrum.size(), kSummaryEigenvalues);
  for (std::size_t e = 0; e < eigenvalues_kept; ++e)
    at(row, eigenvalues + int(e)) = set.log_spectrum[e];
  at(row, eigenvalue_count) = float(set.log_spectrum.size());

  if (set.rigid.size() == panorama_size()) {
    double parts[kSummaryRigidParts] = {};
    const std::size_t per_map = panorama_size() / 6;
    for (std::size_t i = 0; i < set.rigid.size(); ++i)
      parts[3 * (i / per_map) + std::size_t(panorama_part(int(i % per_map)))] += set.rigid[i];
    for (int p = 0; p < kSummaryRigidParts; ++p) at(row, rigid + p) = float(parts[p]);
  } else {
    for (int p = 0; p < kSummaryRigidParts; ++p)
      at(row, rigid + p) = std::numeric_limits<float>::quiet_NaN();
  }

  const std::span<const ChartDescriptor> groups[2] = {set.annuli, set.disks};
  std::vector<std::pair<float, float>> charts;  // (area, mean), largest first
  for (int g = 0; g < 2; ++g) {
    const int first = chart_group(g);
    charts.clear();
    for (const ChartDescriptor& chart : groups[g])
      charts.push_back({chart.area_ratio, mean_sample(chart)});
    std::sort(charts.begin(), charts.end(), std::greater<>());
    float smallest = charts.empty() ? 0 : std::numeric_limits<float>::max();
    for (int s = 0; s < kSummarySlots; ++s) {
      const bool used = std::size_t(s) < charts.size();
      at(row, first + slot_mean + s) = used ? charts[std::size_t(s)].second : kFar;
      at(row, first + slot_area + s) = used ? charts[std::size_t(s)].first : 0;
    }
    float lowest = kFar, highest = -kFar, rest_smallest = 0;
    if (charts.size() > kSummarySlots) rest_smallest = std::numeric_limits<float>::max();
    for (std::size_t i = 0; i < charts.size(); ++i) {
      smallest = std::min(smallest, charts[i].first);
      if (i < kSummarySlots) continue;
      lowest = std::min(lowest, charts[i].second);
      highest = std::max(highest, charts[i].second);
      rest_smallest = std::min(rest_smallest, charts[i].first);
    }
    at(row, first + rest_lowest_mean) = lowest;
    at(row, first + rest_highest_mean) = highest;
    at(row, first + rest_smallest_area) = rest_smallest;
    at(row, first + smallest_area) = smallest;
    at(row, first + chart_count) = float(charts.size());
  }
}

}  // namespace reebdex
