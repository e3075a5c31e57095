// The compact summary of each model that the first stage of ranking reads (docs/matching.md,
// Ranking): a fixed number of floats a model, stored column by column for a run of models (one
// snapshot page), so that a bound over many models streams through memory and vectorises.
//
// The columns are cut in blocks of kSummaryLanes models, each block's columns one after the
// other: a vector loads one column of a block, and a scan reads memory in one stream (one
// column after another over a whole page defeated the hardware prefetcher: 80 ns a model from
// memory, against 16 in cache).
//
// What a model's summary keeps: the logarithms of its first eigenvalues, sums of its panoramic
// views over three parts of each map's coefficients, and for each chart group (annuli, disks) the
// mean samples and areas of its largest charts, the range of the others', and its chart count. From
// these SummaryBound (summary_bound.h) computes a lower bound of every default distance.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/matching/chart_set.h"

namespace reebdex {

// Models a block holds: the widest vector of floats (AVX-512).
constexpr std::size_t kSummaryLanes = 16;
// Eigenvalues kept (the collections' default count: the spectral term is then exact).
constexpr int kSummaryEigenvalues = 20;
// Panoramic views: 3 cylinders x 2 maps x 3 parts of their coefficients.
constexpr int kSummaryRigidParts = 18;
// The column of each value (a model's row is the same position in every column).
namespace summary_column {
constexpr int eigenvalues = 0;                                       // kSummaryEigenvalues of them
constexpr int eigenvalue_count = eigenvalues + kSummaryEigenvalues;  // all the model has
constexpr int rigid = eigenvalue_count + 1;  // kSummaryRigidParts; NaN without views
// Per chart group g (0 annuli, 1 disks), kGroupColumns columns from chart_group(g): the means and
// areas of its kSummarySlots largest charts (a slot without a chart far from every mean, area 0),
// the range of the other charts' means and their smallest area, the group's smallest area and
// its chart count.
constexpr int kSummarySlots = 4;
constexpr int charts = rigid + kSummaryRigidParts;
constexpr int slot_mean = 0, slot_area = kSummarySlots;
constexpr int rest_lowest_mean = 2 * kSummarySlots, rest_highest_mean = rest_lowest_mean + 1,
              rest_smallest_area = rest_lowest_mean + 2, smallest_area = rest_lowest_mean + 3,
              chart_count = rest_lowest_mean + 4;
constexpr int kGroupColumns = chart_count + 1;
constexpr int chart_group(int g) {
  return charts + kGroupColumns * g;
}
constexpr int count = charts + 2 * kGroupColumns;
}  // namespace summary_column

// The mean of a chart's samples: a chart distance (the mean of |a - b|) is at least the
// difference of two charts' means.
float mean_sample(const ChartDescriptor& chart);

// The parts of one map's coefficients (panoramic_views.h keeps them row by row, 9 rows of
// heights -4..4 and 9 angular frequencies 0..8): the constant one, its 5 neighbours, the rest.
// The L1 distance of two maps is at least the sum over parts of the difference of part sums.
int panorama_part(int coefficient);

class SummaryColumns {
 public:
  SummaryColumns() = default;
  explicit SummaryColumns(std::span<const ChartSet> sets);

  std::size_t size() const { return size_; }
  std::size_t blocks() const { return (size_ + kSummaryLanes - 1) / kSummaryLanes; }
  // Column c of block b: kSummaryLanes values, the rows past size() zero (never ranked).
  const float* lanes(std::size_t b, int c) const {
    return values_.data() + (b * summary_column::count + std::size_t(c)) * kSummaryLanes;
  }
  float value(std::size_t row, int c) const {
    return lanes(row / kSummaryLanes, c)[row % kSummaryLanes];
  }

 private:
  float& at(std::size_t row, int c) {
    return values_[((row / kSummaryLanes) * summary_column::count + std::size_t(c)) *
                       kSummaryLanes +
                   row % kSummaryLanes];
  }
  void add(std::size_t row, const ChartSet& set);

  std::size_t size_ = 0;
  std::vector<float> values_;  // blocks() blocks of summary_column::count columns
};

}  // namespace reebdex
