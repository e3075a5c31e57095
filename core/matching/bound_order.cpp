#include "core/matching/bound_order.h"

#include <algorithm>
#include <cmath>

namespace reebdex {
namespace {

constexpr std::size_t kFirstBatch = 4096;  // models; each next batch four times more
constexpr std::size_t kSampleStride = 64;

}  // namespace

BoundOrder::BoundOrder(std::span<const float> bounds, std::span<const std::uint8_t> admitted)
    : bounds_(bounds), admitted_(admitted) {
  std::vector<float> sample;
  for (std::size_t i = 0; i < bounds.size(); i += kSampleStride)
    if (admitted.empty() || admitted[i]) sample.push_back(bounds[i]);
  std::sort(sample.begin(), sample.end());
  // The sample's quantiles at 4,096, 16,384, ... models: batches of about those sizes.
  for (std::size_t models = kFirstBatch; models / kSampleStride < sample.size(); models *= 4) {
    const float at = sample[models / kSampleStride];
    if (thresholds_.empty() || at > thresholds_.back()) thresholds_.push_back(at);
  }
  thresholds_.push_back(std::numeric_limits<float>::infinity());
}

void BoundOrder::fill() {
  sorted_.clear();
  next_ = 0;
  while (sorted_.empty() && batch_ < thresholds_.size()) {
    const float above =
                    batch_ == 0 ? -std::numeric_limits<float>::infinity() : thresholds_[batch_ - 1],
                upto = thresholds_[batch_];
    const bool first = batch_ == 0;
    for (std::size_t i = 0; i < bounds_.size(); ++i) {
      const float b = bounds_[i];
      if ((admitted_.empty() || admitted_[i]) && b <= upto && (first || b > above))
        sorted_.push_back(int(i));
    }
    ++batch_;
  }
  std::sort(sorted_.begin(), sorted_.end(), [&](int a, int b) {
    return bounds_[std::size_t(a)] < bounds_[std::size_t(b)] ||
           (bounds_[std::size_t(a)] == bounds_[std::size_t(b)] && a < b);
  });
}

float BoundOrder::next_bound() {
  if (next_ == sorted_.size()) fill();
  return next_ < sorted_.size() ? bounds_[std::size_t(sorted_[next_])]
                                : std::numeric_limits<float>::infinity();
}

int BoundOrder::take() {
  return sorted_[next_++];
}

}  // namespace reebdex
