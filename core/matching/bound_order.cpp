#include "core/matching/bound_order.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace reebdex {
namespace {

constexpr std::size_t kFirstBatch = 4096;  // models; each next batch four times more
constexpr std::size_t kSampleStride = 64;

// A bound and its position as one integer that sorts as (bound, position) does: the float's bits
// turned so that their unsigned order is the floats' (no NaN reaches here), then the position.
// Sorting these rather than positions compared through the bounds reads no other memory: the
// indirect sort's random reads of the bounds took 4-5 % of a million-model search's CPU.
std::uint64_t sort_key(float bound, int position) {
  if (bound == 0) bound = 0;  // -0 is +0's tie, not below it
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(bound);
  const std::uint32_t ordered = (bits & 0x80000000u) ? ~bits : bits | 0x80000000u;
  return (std::uint64_t(ordered) << 32) | std::uint32_t(position);
}

float bound_of(std::uint64_t key) {
  const std::uint32_t ordered = std::uint32_t(key >> 32);
  return std::bit_cast<float>((ordered & 0x80000000u) ? ordered & 0x7fffffffu : ~ordered);
}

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
        sorted_.push_back(sort_key(b, int(i)));
    }
    ++batch_;
  }
  std::sort(sorted_.begin(), sorted_.end());
}

float BoundOrder::next_bound() {
  if (next_ == sorted_.size()) fill();
  return next_ < sorted_.size() ? bound_of(sorted_[next_]) : std::numeric_limits<float>::infinity();
}

int BoundOrder::take() {
  return int(std::uint32_t(sorted_[next_++]));
}

}  // namespace reebdex
