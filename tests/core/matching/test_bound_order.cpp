// The order the ranking takes its candidates in: every admitted model once, by its first-stage
// bound, ties by position, whatever the bounds' spread (ties, -infinity, -0 against +0,
// denormals, the largest floats, values of either sign) and whatever the mask leaves out; the
// batches are sorted as far as they are taken, so one taken only in part hands out the same prefix.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "core/matching/bound_order.h"

namespace reebdex {
namespace {

// The whole order as a full sort gives it.
std::vector<int> sorted_order(const std::vector<float>& bounds,
                              const std::vector<std::uint8_t>& admitted) {
  std::vector<int> out;
  for (std::size_t i = 0; i < bounds.size(); ++i)
    if (admitted.empty() || admitted[i]) out.push_back(int(i));
  std::stable_sort(out.begin(), out.end(),
                   [&](int a, int b) { return bounds[std::size_t(a)] < bounds[std::size_t(b)]; });
  return out;
}

std::vector<int> handed_out(const std::vector<float>& bounds,
                            const std::vector<std::uint8_t>& admitted, std::size_t most) {
  BoundOrder order(bounds, admitted);
  std::vector<int> out;
  while (out.size() < most && order.next_bound() != std::numeric_limits<float>::infinity()) {
    const float b = order.next_bound();
    const int position = order.take();
    EXPECT_EQ(b, bounds[std::size_t(position)]) << "the bound handed out is not the model's";
    out.push_back(position);
  }
  return out;
}

std::vector<float> random_bounds(std::mt19937& rng, std::size_t n) {
  std::uniform_int_distribution<int> kind(0, 11), level(-40, 40);
  std::normal_distribution<float> spread(0, 3);
  std::vector<float> bounds(n);
  for (float& b : bounds) {
    switch (kind(rng)) {
      case 0:
        b = -std::numeric_limits<float>::infinity();
        break;  // bounds nothing
      case 1:
        b = 0.0f;
        break;
      case 2:
        b = -0.0f;
        break;
      case 3:
        b = float(level(rng)) / 8;
        break;  // many exact ties
      default:
        b = spread(rng);
    }
  }
  return bounds;
}

TEST(BoundOrder, HandsOutEveryModelByBoundTiesByPosition) {
  std::mt19937 rng(5);
  for (std::size_t n : {std::size_t(1), std::size_t(100), std::size_t(5000), std::size_t(300000)}) {
    const std::vector<float> bounds = random_bounds(rng, n);
    EXPECT_EQ(handed_out(bounds, {}, n + 1), sorted_order(bounds, {})) << n << " models";
  }
}

TEST(BoundOrder, LeavesOutWhatTheMaskLeavesOut) {
  std::mt19937 rng(6);
  const std::vector<float> bounds = random_bounds(rng, 100000);
  std::vector<std::uint8_t> admitted(bounds.size());
  std::bernoulli_distribution one_in_a_hundred(0.01);
  for (std::uint8_t& a : admitted) a = one_in_a_hundred(rng);
  EXPECT_EQ(handed_out(bounds, admitted, bounds.size()), sorted_order(bounds, admitted));
}

// The ranking stops after a few percent: the prefix it took is the full order's.
TEST(BoundOrder, APrefixIsTheFullOrdersPrefix) {
  std::mt19937 rng(7);
  const std::vector<float> bounds = random_bounds(rng, 400000);
  const std::vector<int> all = sorted_order(bounds, {});
  for (std::size_t most : {std::size_t(10), std::size_t(4097), std::size_t(30000)}) {
    const std::vector<int> prefix = handed_out(bounds, {}, most);
    EXPECT_EQ(prefix, std::vector<int>(all.begin(), all.begin() + std::ptrdiff_t(most)));
  }
}

TEST(BoundOrder, FinishHandsOutNothingMore) {
  const std::vector<float> bounds = {3, 1, 2};
  BoundOrder order(bounds, {});
  EXPECT_EQ(order.next_bound(), 1.0f);
  order.finish();
  EXPECT_EQ(order.next_bound(), std::numeric_limits<float>::infinity());
}

}  // namespace
}  // namespace reebdex
