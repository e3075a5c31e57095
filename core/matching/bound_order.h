// The models of a ranking in the order of their first-stage bounds (summary_bound.h), ties by
// position, sorted only as far as the ranking reaches: it stops after a few percent of the
// models, and sorting a million of them would cost a tenth of a query. The order is handed out
// in batches: those below a threshold taken from a sample of the bounds, then below the next.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace reebdex {

class BoundOrder {
 public:
  // bounds: one a model; admitted (when not empty) one a model, 0 for those left out.
  BoundOrder(std::span<const float> bounds, std::span<const std::uint8_t> admitted);

  // The next model's bound, +infinity when none is left.
  float next_bound();
  // The next model's position; call only after next_bound() was finite or -infinity.
  int take();
  // Hands out nothing more: the ranking has taken the rest by another road.
  void finish() {
    batch_ = thresholds_.size();
    sorted_.clear();
    next_ = 0;
  }

 private:
  void fill();  // the next batch, sorted

  std::span<const float> bounds_;
  std::span<const std::uint8_t> admitted_;
  std::vector<float> thresholds_;      // the batches' upper ends, rising, the last +infinity
  std::size_t batch_ = 0;              // the next batch to fill
  std::vector<std::uint64_t> sorted_;  // (bound, position) keys, bound_order.cpp
  std::size_t next_ = 0;
};

}  // namespace reebdex
