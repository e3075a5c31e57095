// The workers of each class (api/request_workers.h): keyed requests are served or wait, as many
// as the workers plus the queue, a burst included (they are counted until served, not until a
// worker starts them); past it, and past the keyless share, a request is refused at once.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

#include "api/request_workers.h"

namespace {

using namespace reebdex;

// Jobs that hold their worker until released.
class Gate {
 public:
  std::function<void()> job() {
    return [this] {
      std::unique_lock lock(mutex_);
      opened_.wait(lock, [this] { return open_; });
      ++done_;
    };
  }
  void open() {
    std::lock_guard lock(mutex_);
    open_ = true;
    opened_.notify_all();
  }
  int done() {
    std::lock_guard lock(mutex_);
    return done_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable opened_;
  bool open_ = false;
  int done_ = 0;
};

TEST(RequestWorkers, AKeyedBurstUpToWorkersAndQueueIsTakenThenRefused) {
  Gate gate;
  RequestWorkers workers(2, 1, 2, 1);
  // At once, before any worker has woken up: all four are taken.
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(workers.submit(RequestClass::keyed, gate.job())) << i;
  EXPECT_FALSE(workers.submit(RequestClass::keyed, gate.job()));
  EXPECT_TRUE(workers.submit(RequestClass::health, [] {}));  // /health is never refused
  gate.open();
  for (int i = 0; i < 200 && gate.done() < 4; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(gate.done(), 4);
  // Served ones give their places back.
  bool taken = false;
  for (int i = 0; i < 200 && !(taken = workers.submit(RequestClass::keyed, [] {})); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_TRUE(taken);
  workers.stop();
}

TEST(RequestWorkers, KeylessRequestsHoldOnlyTheirShare) {
  Gate gate;
  RequestWorkers workers(4, 2, 4, 1);
  EXPECT_TRUE(workers.submit(RequestClass::unauthenticated, gate.job()));
  EXPECT_TRUE(workers.submit(RequestClass::unauthenticated, gate.job()));
  EXPECT_FALSE(workers.submit(RequestClass::unauthenticated, gate.job()));
  EXPECT_TRUE(workers.submit(RequestClass::keyed, gate.job()));
  gate.open();
  workers.stop();  // runs what is queued, then ends
  EXPECT_EQ(gate.done(), 3);
}

}  // namespace
