// Work on a thread of its own stops with the starting thread's deadline, whose hook may answer on
// that thread only; a time limit holds on the work's thread as on the starter's.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <thread>

#include "core/base/watched_thread.h"

namespace {

using namespace reebdex;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// Spins until its deadline passes (or 10 s, a failure), and says why it stopped.
struct SpinUntilStopped {
  std::optional<Error>& why;
  void operator()(const AnalysisDeadline& deadline) const {
    const auto give_up = Clock::now() + std::chrono::seconds(10);
    while (!deadline.passed() && Clock::now() < give_up) std::this_thread::yield();
    why = deadline.reached();
  }
};

TEST(WatchedThread, AHookAnsweringOnTheStartersThreadOnlyStopsTheWork) {
  const std::thread::id starter = std::this_thread::get_id();
  std::atomic<bool> gone = false;
  std::atomic<int> asked_elsewhere = 0;
  const AnalysisDeadline deadline = AnalysisDeadline::after(0, [&] {
    if (std::this_thread::get_id() != starter) return ++asked_elsewhere < 0;
    return gone.load();
  });
  std::optional<Error> why;
  WatchedThread work(deadline, SpinUntilStopped{why});
  std::thread client([&] {
    std::this_thread::sleep_for(milliseconds(100));
    gone = true;
  });
  const auto start = Clock::now();
  work.wait();
  client.join();
  EXPECT_LT(Clock::now() - start, milliseconds(100 + 500)) << "the work went on";
  ASSERT_TRUE(why);
  EXPECT_EQ(why->code, "analysis_cancelled");
  EXPECT_EQ(asked_elsewhere, 0) << "the starter's hook was asked on the work's thread";
}

TEST(WatchedThread, ATimeLimitStopsTheWorkWithItsOwnError) {
  const AnalysisDeadline deadline = AnalysisDeadline::after(0.1);
  std::optional<Error> why;
  WatchedThread work(deadline, SpinUntilStopped{why});
  work.wait();
  ASSERT_TRUE(why);
  EXPECT_EQ(why->code, "analysis_timeout");
}

TEST(WatchedThread, AbandonedOrDestroyedTheWorkStops) {
  const AnalysisDeadline never;
  std::optional<Error> abandoned_why, destroyed_why;
  {
    WatchedThread work(never, SpinUntilStopped{abandoned_why});
    work.abandon();
    work.wait();
  }
  const auto start = Clock::now();
  { WatchedThread work(never, SpinUntilStopped{destroyed_why}); }
  EXPECT_LT(Clock::now() - start, milliseconds(500));
  ASSERT_TRUE(abandoned_why && destroyed_why);
  EXPECT_EQ(abandoned_why->code, "analysis_cancelled");
  EXPECT_EQ(destroyed_why->code, "analysis_cancelled");
}

TEST(WatchedThread, WorkThatEndsByItselfIsWaitedFor) {
  const AnalysisDeadline never;
  int result = 0;
  WatchedThread work(never, [&](const AnalysisDeadline&) {
    std::this_thread::sleep_for(milliseconds(50));
    result = 42;
  });
  work.wait();
  EXPECT_EQ(result, 42);
  work.wait();  // a second wait returns at once
}

}  // namespace
