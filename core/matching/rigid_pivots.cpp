#include "core/matching/rigid_pivots.h"

#include <algorithm>
#include <limits>

#include "core/signatures/panoramic_views.h"

namespace reebdex {

std::shared_ptr<const RigidPivots> RigidPivots::chosen_from(std::size_t count,
                                                            const ViewsAt& views) {
  std::vector<std::span<const float>> sample;
  // Positions j * count / n: a whole step (count / n) stopped at the first n positions, short of
  // the collection's end by up to half of it (1,024 of 2,047).
  const std::size_t n = std::min(count, kPivotSample);
  for (std::size_t j = 0; j < n; ++j)
    if (std::span<const float> v = views(j * count / n); v.size() == panorama_size())
      sample.push_back(v);
  std::vector<std::vector<float>> chosen;
  if (sample.empty()) return std::make_shared<const RigidPivots>(std::move(chosen));
  // nearest[i]: the distance of sample i to the nearest pivot chosen; to the sample's first
  // before any is, which only picks the first pivot (the sample's first is no pivot until it is
  // the farthest from those chosen).
  std::vector<double> nearest(sample.size());
  for (std::size_t i = 0; i < sample.size(); ++i)
    nearest[i] = panoramic_distance(sample[i], sample[0]);
  while (chosen.size() < std::size_t(kSummaryPivots)) {
    const std::size_t far =
        std::size_t(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
    if (!(nearest[far] > 0) && !chosen.empty()) break;  // every sampled view is one chosen
    chosen.emplace_back(sample[far].begin(), sample[far].end());
    const bool first = chosen.size() == 1;
    for (std::size_t i = 0; i < sample.size(); ++i) {
      const double d = panoramic_distance(sample[i], chosen.back());
      nearest[i] = first ? d : std::min(nearest[i], d);
    }
  }
  return std::make_shared<const RigidPivots>(chosen);
}

RigidPivots::RigidPivots(const std::vector<std::vector<float>>& views) {
  // At most kSummaryPivots, each of panorama_size(): distances() writes one a pivot and reads
  // each as three cylinders of a third of that.
  for (const std::vector<float>& v : views)
    if (v.size() == panorama_size() && count_ < kSummaryPivots) {
      views_.insert(views_.end(), v.begin(), v.end());
      ++count_;
    }
}

std::shared_ptr<const RigidPivots> RigidPivots::chosen_from(std::span<const ChartSet> sets) {
  return chosen_from(sets.size(),
                     [sets](std::size_t i) { return std::span<const float>(sets[i].rigid); });
}

bool RigidPivots::distances(std::span<const float> views, float (&out)[kSummaryPivots]) const {
  if (views.size() != panorama_size()) return false;
  const std::span<const float> all(views_);
  for (int p = 0; p < count_; ++p)
    out[p] =
        float(panoramic_distance(views, all.subspan(std::size_t(p) * views.size(), views.size())));
  return true;
}

}  // namespace reebdex
