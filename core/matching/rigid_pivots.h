// A few models of a collection whose rigid distance to every model the summary keeps
// (summary_columns.h), so that ranking's first stage bounds the rigid term by the triangle
// inequality: |d(q, p) - d(m, p)| <= d(q, m) for any pivot p. The rigid distance is a metric of
// the views up to the pairing of cylinders: L1 is one, and the six pairings are a group that acts
// on both sides alike (docs/matching.md, Ranking).
//
// The part sums of the views bound the term poorly (a map's coefficients sum to 1, so their part
// sums differ little): on a collection ranked mostly by the rigid term they let most models
// through. A pivot near a model's class tells its rigid distance to within the query's distance
// to that pivot.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "core/matching/chart_set.h"

namespace reebdex {

// Pivots a summary keeps (its columns: one a pivot).
constexpr int kSummaryPivots = 32;
// Models sampled, evenly by position, to choose the pivots from.
constexpr std::size_t kPivotSample = 1024;

class RigidPivots {
 public:
  // The views of position i of `count` models (empty: none). The pivots are chosen farthest
  // first among an even sample of those whose views are of panorama_size(): the first is the
  // sampled model farthest from the sample's first, each next the one farthest from those chosen.
  // Fewer when the sample has fewer distinct views; none when it has none.
  using ViewsAt = std::function<std::span<const float>(std::size_t)>;
  static std::shared_ptr<const RigidPivots> chosen_from(std::size_t count, const ViewsAt& views);
  // The same, from the views of `sets`.
  static std::shared_ptr<const RigidPivots> chosen_from(std::span<const ChartSet> sets);
  // Pivots given as they are: the first kSummaryPivots of panorama_size() (others are left out).
  explicit RigidPivots(const std::vector<std::vector<float>>& views);

  int size() const { return count_; }
  // The rigid distance of `views` to each pivot (panoramic_distance), rounded to float, into
  // out[0, size()); false (nothing written) for views that are not of panorama_size().
  bool distances(std::span<const float> views, float (&out)[kSummaryPivots]) const;

 private:
  int count_ = 0;
  std::vector<float> views_;  // the pivots' views one after the other
};

}  // namespace reebdex
