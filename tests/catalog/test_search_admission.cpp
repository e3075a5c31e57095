// catalog/search_admission.h: the searches running share the thread budget (a search alone gets
// it all, never less than one each), at most `running` hold a place, waiters are admitted in
// arrival order, and past `queued` waiting a search is refused with "overloaded" at once.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "catalog/search_admission.h"

namespace {

using reebdex::SearchAdmission;
using reebdex::SearchLimits;

void wait_until(const std::function<bool()>& condition) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!condition() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(condition());
}

TEST(SearchAdmission, TheRunningSearchesShareTheThreads) {
  SearchAdmission admission;
  const SearchLimits limits{4, 8, 0};
  auto first = admission.enter(limits);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->threads(), 4) << "a search alone ranks with the whole budget";
  {
    auto second = admission.enter(limits);
    ASSERT_TRUE(second);
    EXPECT_EQ(first->threads(), 2);
    EXPECT_EQ(second->threads(), 2);
    auto third = admission.enter(limits);
    ASSERT_TRUE(third);
    EXPECT_EQ(third->threads(), 1);  // 4 / 3, rounded down
    std::vector<SearchAdmission::Place> more;
    for (int i = 0; i < 5; ++i) more.push_back(admission.enter(limits).value());
    EXPECT_EQ(admission.running(), 8);
    EXPECT_EQ(first->threads(), 1) << "never less than one thread";
  }
  EXPECT_EQ(admission.running(), 1) << "a place is given back when its search ends";
  EXPECT_EQ(first->threads(), 4);
}

TEST(SearchAdmission, PastTheQueueASearchIsRefusedAtOnce) {
  SearchAdmission admission;
  const SearchLimits limits{2, 1, 2};
  std::optional<SearchAdmission::Place> held;
  held.emplace(admission.enter(limits).value());
  std::mutex mutex;
  std::vector<int> order;
  std::vector<std::thread> waiters;
  for (int i = 0; i < 2; ++i) {
    waiters.emplace_back([&, i] {
      auto place = admission.enter(limits);
      ASSERT_TRUE(place);
      std::lock_guard lock(mutex);
      order.push_back(i);
    });
    wait_until([&] { return admission.waiting() == i + 1; });
  }
  const auto refused = admission.enter(limits);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, "overloaded");
  EXPECT_EQ(admission.waiting(), 2) << "a refused search leaves the queue as it was";
  held.reset();
  for (std::thread& t : waiters) t.join();
  EXPECT_EQ(order, (std::vector<int>{0, 1})) << "admitted in arrival order";
  EXPECT_EQ(admission.running(), 0);
  EXPECT_EQ(admission.waiting(), 0);
  EXPECT_TRUE(admission.enter(limits)) << "the queue empties, and searches are let in again";
}

TEST(SearchAdmission, WithNoQueueASearchIsRefusedOnlyWhenAllPlacesAreTaken) {
  SearchAdmission admission;
  const SearchLimits limits{2, 2, 0};
  auto first = admission.enter(limits);
  auto second = admission.enter(limits);
  ASSERT_TRUE(first);
  ASSERT_TRUE(second);
  const auto third = admission.enter(limits);
  ASSERT_FALSE(third);
  EXPECT_EQ(third.error().code, "overloaded");
}

}  // namespace
