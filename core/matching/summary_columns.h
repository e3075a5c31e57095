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
// these, and its rigid distances to a few pivot models of the collection (rigid_pivots.h),
// SummaryBound (summary_bound.h) computes a lower bound of every default distance.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/matching/chart_set.h"
#include "core/matching/rigid_pivots.h"

namespace reebdex {

// Models a block holds: the widest vector of floats (AVX-512).
constexpr std::size_t kSummaryLanes = 16;
// Eigenvalues kept (the collections' default count: the spectral term is then exact).
constexpr int kSummaryEigenvalues = 20;
// Panoramic views: 3 cylinders x 2 maps x kPanoramaParts parts of their coefficients.
constexpr int kPanoramaParts = 6;
constexpr int kCylinderParts = 2 * kPanoramaParts;
constexpr int kSummaryRigidParts = 3 * kCylinderParts;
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

// The summary keeps half floats (IEEE binary16: 166 bytes a model, not 332, and 64 for the pivot
// distances; the first stage reads
// every model's summary for every query, and memory's bandwidth is what it waits on). A stored
// value is within summary_error of the value it rounds; the bound widens every difference by it.
// Values are first clamped to +-kSummaryFar (the query's too: clamping both never lengthens a
// difference), which also marks a slot without a chart.
constexpr float kSummaryFar = 60000.0f;
float summary_clamp(float value);
// |stored - value| <= this, for the half-float `stored` that `value` (clamped) rounded to.
inline float summary_error(float stored) {
  return (stored < 0 ? -stored : stored) * (1.0f / 2048) + 3e-8f;
}

// The mean of a chart's samples: a chart distance (the mean of |a - b|) is at least the
// difference of two charts' means.
float mean_sample(const ChartDescriptor& chart);

// The parts of one map's coefficients (panoramic_views.h keeps them row by row, 9 rows of
// heights -4..4 and 9 angular frequencies 0..8), by the larger of the two frequencies: 0, 1, 2,
// 3, 4, and 5 to 8. The L1 distance of two maps is at least the sum over parts of the difference
// of part sums.
int panorama_part(int coefficient);
// The part sums of a descriptor of panorama_size(), cylinder by cylinder, map by map; false
// (and nothing written) for a descriptor of another size.
bool panorama_part_sums(std::span<const float> descriptor, float (&parts)[kSummaryRigidParts]);

class SummaryColumns {
 public:
  SummaryColumns() = default;
  // Without pivots (null, or none chosen) the pivot columns are 0 and bound nothing.
  explicit SummaryColumns(std::span<const ChartSet> sets,
                          std::shared_ptr<const RigidPivots> pivots = nullptr);

  std::size_t size() const { return size_; }
  std::size_t blocks() const { return (size_ + kSummaryLanes - 1) / kSummaryLanes; }
  // Column c of block b: kSummaryLanes half floats (their bits), the rows past size() zero
  // (never ranked).
  const std::uint16_t* lanes(std::size_t b, int c) const {
    return values_.data() + (b * summary_column::count + std::size_t(c)) * kSummaryLanes;
  }
  // The stored value, as a float.
  float value(std::size_t row, int c) const;
  // The rigid distances to the pivots (rigid_pivots.h), kept apart in blocks of their own, so
  // that a ranking without the rigid term does not read them: pivot p of block b, as lanes().
  // 0 past the pivots there are and for a model without views.
  const std::uint16_t* pivot_lanes(std::size_t b, int p) const {
    return pivot_values_.data() + (b * kSummaryPivots + std::size_t(p)) * kSummaryLanes;
  }
  float pivot_value(std::size_t row, int p) const;
  // The pivots of the pivot columns; null without.
  const RigidPivots* pivots() const { return pivots_.get(); }

 private:
  void store(std::size_t row, int c, float value);
  void add(std::size_t row, const ChartSet& set);

  std::size_t size_ = 0;
  std::shared_ptr<const RigidPivots> pivots_;
  std::vector<std::uint16_t> values_;        // blocks() blocks of summary_column::count columns
  std::vector<std::uint16_t> pivot_values_;  // blocks() blocks of kSummaryPivots; empty without
};

}  // namespace reebdex
