// api/admission_queue.h: never more than N inside, and waiters admitted in arrival order (the
// property std::counting_semaphore lacked, which gave the daemon multi-second tail latencies).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "api/admission_queue.h"

namespace {

using reebdex::AdmissionQueue;

void wait_until(const std::function<bool()>& condition) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!condition() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(condition());
}

// Eight threads arrive one after another while the only place is held; they must get in in the
// order they arrived.
TEST(AdmissionQueue, AdmitsInArrivalOrder) {
  AdmissionQueue queue(1);
  std::optional<AdmissionQueue::Place> held;
  held.emplace(queue);
  std::mutex mutex;
  std::vector<int> order;
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i) {
    threads.emplace_back([&, i] {
      const AdmissionQueue::Place place(queue);
      std::lock_guard lock(mutex);
      order.push_back(i);
    });
    wait_until([&] { return queue.waiting() == i + 1; });  // thread i has taken its ticket
  }
  held.reset();
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(queue.inside(), 0);
}

// Many threads hammering a queue of 3 never find more than 3 inside, and all get through.
TEST(AdmissionQueue, NeverMoreThanItsCapacityInside) {
  AdmissionQueue queue(3);
  std::atomic<int> inside{0}, most{0}, done{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < 16; ++i)
    threads.emplace_back([&] {
      for (int r = 0; r < 200; ++r) {
        const AdmissionQueue::Place place(queue);
        const int now = ++inside;
        for (int seen = most; now > seen && !most.compare_exchange_weak(seen, now);) {
        }
        std::this_thread::yield();
        --inside;
      }
      ++done;
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(done, 16);
  EXPECT_LE(most, 3);
  EXPECT_GE(most, 2);  // it is a queue of 3, not of 1
}

}  // namespace
