#include "core/matching/summary_columns.h"

#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "core/signatures/panoramic_views.h"

namespace reebdex {
namespace {

// The mean of a slot without a chart, and the range of a group without charts: far from every
// chart, finite so that a product with an area of 0 stays 0.
constexpr float kFar = kSummaryFar;

}  // namespace

float summary_clamp(float value) {
  return std::clamp(value, -kSummaryFar, kSummaryFar);
}

namespace {

float from_half(std::uint16_t bits) {
  Imath::half h;
  h.setBits(bits);
  return float(h);
}

}  // namespace

float SummaryColumns::value(std::size_t row, int c) const {
  return from_half(lanes(row / kSummaryLanes, c)[row % kSummaryLanes]);
}

float SummaryColumns::pivot_value(std::size_t row, int p) const {
  return pivot_values_.empty()
             ? 0
             : from_half(pivot_lanes(row / kSummaryLanes, p)[row % kSummaryLanes]);
}

void SummaryColumns::store(std::size_t row, int c, float value) {
  // NaN (no views) stays NaN; the rest rounds to the nearest half float.
  const Imath::half h(std::isnan(value) ? value : summary_clamp(value));
  values_[((row / kSummaryLanes) * summary_column::count + std::size_t(c)) * kSummaryLanes +
          row % kSummaryLanes] = h.bits();
}

float mean_sample(const ChartDescriptor& chart) {
  double sum = 0;
  for (float x : chart.samples.values()) sum += x;
  return float(sum / kSignatureSamples);
}

int panorama_part(int coefficient) {
  const PanoramaOptions o;
  const int columns = o.angular_frequencies + 1;
  const int height = std::abs(coefficient / columns - o.height_frequencies),
            angular = coefficient % columns;
  return std::min(std::max(height, angular), kPanoramaParts - 1);
}

bool panorama_part_sums(std::span<const float> descriptor, float (&parts)[kSummaryRigidParts]) {
  if (descriptor.size() != panorama_size()) return false;
  double sums[kSummaryRigidParts] = {};
  const std::size_t per_map = panorama_size() / 6;
  for (std::size_t i = 0; i < descriptor.size(); ++i)
    sums[kPanoramaParts * (i / per_map) + std::size_t(panorama_part(int(i % per_map)))] +=
        descriptor[i];
  for (int p = 0; p < kSummaryRigidParts; ++p) parts[p] = float(sums[p]);
  return true;
}

SummaryColumns::SummaryColumns(std::span<const ChartSet> sets,
                               std::shared_ptr<const RigidPivots> pivots)
    : size_(sets.size()), pivots_(std::move(pivots)) {
  if (pivots_ && pivots_->size() == 0) pivots_ = nullptr;
  if (pivots_) pivot_values_.assign(blocks() * kSummaryPivots * kSummaryLanes, 0);
  values_.assign(blocks() * summary_column::count * kSummaryLanes, 0);
  // Rows past size() keep zeros: they are computed with the rest of a vector, never ranked.
  for (std::size_t row = 0; row < sets.size(); ++row) add(row, sets[row]);
}

void SummaryColumns::add(std::size_t row, const ChartSet& set) {
  using namespace summary_column;
  const std::size_t eigenvalues_kept =
      std::min<std::size_t>(set.log_spectrum.size(), kSummaryEigenvalues);
  for (std::size_t e = 0; e < eigenvalues_kept; ++e)
    store(row, eigenvalues + int(e), set.log_spectrum[e]);
  store(row, eigenvalue_count, float(set.log_spectrum.size()));

  float parts[kSummaryRigidParts];
  const bool views = panorama_part_sums(set.rigid, parts);
  for (int p = 0; p < kSummaryRigidParts; ++p)
    store(row, rigid + p, views ? parts[p] : std::numeric_limits<float>::quiet_NaN());
  float to_pivots[kSummaryPivots] = {};
  if (pivots_ && pivots_->distances(set.rigid, to_pivots))
    for (int p = 0; p < pivots_->size(); ++p)
      pivot_values_[((row / kSummaryLanes) * kSummaryPivots + std::size_t(p)) * kSummaryLanes +
                    row % kSummaryLanes] = Imath::half(summary_clamp(to_pivots[p])).bits();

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
      store(row, first + slot_mean + s, used ? charts[std::size_t(s)].second : kFar);
      store(row, first + slot_area + s, used ? charts[std::size_t(s)].first : 0);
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
    store(row, first + rest_lowest_mean, lowest);
    store(row, first + rest_highest_mean, highest);
    store(row, first + rest_smallest_area, rest_smallest);
    store(row, first + smallest_area, smallest);
    store(row, first + chart_count, float(charts.size()));
  }
}

}  // namespace reebdex
