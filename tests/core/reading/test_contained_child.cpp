// The contained reader: whatever the child does (crashes, loops, sleeps, allocates without end)
// the parent gets an error value, keeps running, leaks no descriptor and leaves no zombie.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/reading/contained_child.h"
#include "core/reading/mesh_reader.h"

namespace reebdex {
namespace {

std::size_t open_descriptors() {
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd")) {
    (void)entry;
    ++n;
  }
  return n;
}

// No child of this process is left, running or a zombie.
bool no_children_left() {
  return waitpid(-1, nullptr, WNOHANG) < 0 && errno == ECHILD;
}

TEST(ContainedChild, ReturnsTheChildsAnswer) {
  auto answer = run_in_child([] { return std::string("hello\0world", 11); }, {}, nullptr);
  ASSERT_TRUE(answer) << answer.error().message;
  EXPECT_EQ(*answer, std::string("hello\0world", 11));
  EXPECT_TRUE(no_children_left());
}

TEST(ContainedChild, ACrashIsAnErrorValue) {
  auto answer = run_in_child(
      []() -> std::string {
        std::raise(SIGSEGV);
        return "unreachable";
      },
      {}, nullptr);
  ASSERT_FALSE(answer);
  EXPECT_EQ(answer.error().code, "mesh_reader_crashed");
  EXPECT_NE(answer.error().message.find("could not be read"), std::string::npos);
  EXPECT_TRUE(no_children_left());
}

TEST(ContainedChild, AnExceptionIsAnErrorValue) {
  auto answer = run_in_child([]() -> std::string { throw 42; }, {}, nullptr);
  ASSERT_FALSE(answer);
  EXPECT_EQ(answer.error().code, "mesh_reader_crashed");
}

TEST(ContainedChild, TheDeadlineKillsALoopingChild) {
  const AnalysisDeadline deadline = AnalysisDeadline::after(0.3);
  const auto start = std::chrono::steady_clock::now();
  auto answer = run_in_child(
      []() -> std::string {
        for (;;) std::this_thread::yield();
      },
      {}, &deadline);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_FALSE(answer);
  EXPECT_EQ(answer.error().code, "analysis_timeout");
  EXPECT_LT(seconds, 3.0);
  EXPECT_TRUE(no_children_left());
}

TEST(ContainedChild, TheWallLimitKillsASleepingChild) {
  ChildLimits limits;
  limits.wall_seconds = 0.3;
  auto answer = run_in_child(
      []() -> std::string {
        std::this_thread::sleep_for(std::chrono::seconds(30));
        return "late";
      },
      limits, nullptr);
  ASSERT_FALSE(answer);
  EXPECT_EQ(answer.error().code, "mesh_reader_limit");
  EXPECT_TRUE(no_children_left());
}

TEST(ContainedChild, TheChildsMemoryIsLimited) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "RLIMIT_AS is not set under AddressSanitizer";
#endif
  ChildLimits limits;
  limits.memory_bytes = std::size_t(256) << 20;
  // 1 GiB in the child: past its limit, while the parent could easily have it.
  auto answer = run_in_child(
      []() -> std::string {
        try {
          std::string big(std::size_t(1) << 30, 'x');
          return "allocated " + std::to_string(big.size());
        } catch (const std::bad_alloc&) {
          return "bad_alloc";
        }
      },
      limits, nullptr);
  ASSERT_TRUE(answer) << answer.error().message;
  EXPECT_EQ(*answer, "bad_alloc");
}

TEST(ContainedChild, AnAnswerLongerThanTheCapIsRefused) {
  ChildLimits limits;
  limits.max_answer_bytes = 1000;
  auto answer = run_in_child([] { return std::string(5000, 'x'); }, limits, nullptr);
  ASSERT_FALSE(answer);
  EXPECT_EQ(answer.error().code, "mesh_reader_crashed");
  EXPECT_TRUE(no_children_left());
}

TEST(ContainedChild, NoDescriptorLeaks) {
  const std::size_t before = open_descriptors();
  for (int i = 0; i < 20; ++i) {
    (void)run_in_child([] { return std::string("x"); }, {}, nullptr);
    (void)run_in_child([]() -> std::string { std::abort(); }, {}, nullptr);
  }
  EXPECT_EQ(open_descriptors(), before);
  EXPECT_TRUE(no_children_left());
}

TEST(ContainedChild, ReadsFromManyThreadsAtOnce) {
  std::vector<std::thread> threads;
  std::atomic<int> right{0};
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 10; ++i) {
        auto a = run_in_child([t, i] { return std::to_string(t * 100 + i); }, {}, nullptr);
        right += a && *a == std::to_string(t * 100 + i);
      }
    });
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(right.load(), 40);
}

}  // namespace
}  // namespace reebdex
