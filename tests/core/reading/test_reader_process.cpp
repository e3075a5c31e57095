// The reader process seen from the daemon's side: whatever the reader does (crashes, loops,
// waits, allocates without end, answers too much) the parent gets an error value, keeps running,
// leaks no descriptor and leaves no zombie; the file goes in through the reader's stdin whole.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "core/reading/reader_location.h"
#include "core/reading/reader_process.h"
#include "support/reader_probe.h"

namespace reebdex {
namespace {

using testing::run_probe;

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

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(ReaderProcess, ReturnsTheReadersAnswer) {
  auto answer = run_probe("echo", std::string("hello\0world", 11));
  ASSERT_TRUE(answer) << answer.error().message;
  EXPECT_EQ(*answer, std::string("hello\0world", 11));
  EXPECT_TRUE(no_children_left());
}

// More than a socket's and a pipe's buffers both ways: the parent feeds and reads at once.
TEST(ReaderProcess, EightMebibytesGoInAndComeBackWhole) {
  std::string input(std::size_t(8) << 20, '\0');
  std::mt19937 random(7);
  for (char& c : input) c = char(random());
  auto answer = run_probe("echo", input);
  ASSERT_TRUE(answer) << answer.error().message;
  EXPECT_TRUE(*answer == input);
}

TEST(ReaderProcess, ACrashIsAnErrorValue) {
  auto answer = run_probe("crash");
  ASSERT_FALSE(answer);
  EXPECT_EQ(answer.error().code, "mesh_reader_crashed");
  EXPECT_NE(answer.error().message.find("could not be read"), std::string::npos);
  EXPECT_TRUE(no_children_left());
}

TEST(ReaderProcess, AnExceptionIsAnErrorValue) {
  auto answer = run_probe("throw");
  ASSERT_FALSE(answer);
  EXPECT_EQ(answer.error().code, "mesh_reader_crashed");
  EXPECT_NE(answer.error().message.find("exception"), std::string::npos);
}

TEST(ReaderProcess, TheDeadlineKillsASpinningReader) {
  const AnalysisDeadline deadline = AnalysisDeadline::after(0.3);
  const auto start = std::chrono::steady_clock::now();
  auto answer = run_probe("spin", "", {}, &deadline);
  ASSERT_FALSE(answer);
  EXPECT_EQ(answer.error().code, "analysis_timeout");
  EXPECT_LT(seconds_since(start), 3.0);
  EXPECT_TRUE(no_children_left());
}

TEST(ReaderProcess, TheWallLimitKillsAWaitingReader) {
  ChildLimits limits;
  limits.wall_seconds = 0.3;
  auto answer = run_probe("wait", "", limits);
  ASSERT_FALSE(answer);
  EXPECT_EQ(answer.error().code, "mesh_reader_limit");
  EXPECT_TRUE(no_children_left());
}

TEST(ReaderProcess, TheCpuLimitStopsASpinningReader) {
  ChildLimits limits;
  limits.cpu_seconds = 1;
  auto answer = run_probe("spin", "", limits);
  ASSERT_FALSE(answer);
  EXPECT_EQ(answer.error().code, "mesh_reader_limit");
  EXPECT_NE(answer.error().message.find("CPU"), std::string::npos) << answer.error().message;
}

TEST(ReaderProcess, TheReadersMemoryIsLimited) {
  ChildLimits limits;
  limits.memory_bytes = std::size_t(256) << 20;
  // 1 GiB in the reader: past its limit, while this process could easily have it.
  auto answer = run_probe("allocate", std::to_string(std::size_t(1) << 30), limits);
  ASSERT_TRUE(answer) << answer.error().message;
  EXPECT_EQ(*answer, "bad_alloc");
  auto within = run_probe("allocate", std::to_string(std::size_t(64) << 20), limits);
  ASSERT_TRUE(within) << within.error().message;
  EXPECT_EQ(*within, "allocated " + std::to_string(std::size_t(64) << 20));
}

// The allowance is on top of what the reader maps when it starts (its code and libraries, some
// 25 MB): nearly all of it can be allocated, not much more.
TEST(ReaderProcess, TheMemoryAllowanceIsTheParsesOwn) {
  ChildLimits limits;
  limits.memory_bytes = std::size_t(64) << 20;
  auto within = run_probe("allocate", std::to_string(limits.memory_bytes - (4 << 20)), limits);
  ASSERT_TRUE(within) << within.error().message;
  EXPECT_EQ(*within, "allocated " + std::to_string(limits.memory_bytes - (4 << 20)));
  auto past = run_probe("allocate", std::to_string(limits.memory_bytes + (64 << 20)), limits);
  ASSERT_TRUE(past) << past.error().message;
  EXPECT_EQ(*past, "bad_alloc");
}

TEST(ReaderProcess, AnAnswerLongerThanTheCapIsRefused) {
  ChildLimits limits;
  limits.max_answer_bytes = 1000;
  auto answer = run_probe("answer", "5000", limits);
  ASSERT_FALSE(answer);
  EXPECT_EQ(answer.error().code, "mesh_reader_crashed");
  EXPECT_TRUE(no_children_left());
}

TEST(ReaderProcess, NoDescriptorLeaks) {
  const std::size_t before = open_descriptors();
  for (int i = 0; i < 10; ++i) {
    (void)run_probe("echo", "x");
    (void)run_probe("crash");
  }
  EXPECT_EQ(open_descriptors(), before);
  EXPECT_TRUE(no_children_left());
}

TEST(ReaderProcess, ReadsFromManyThreadsAtOnce) {
  std::vector<std::thread> threads;
  std::atomic<int> right{0};
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 10; ++i) {
        const std::string text = std::to_string(t * 100 + i);
        auto a = run_probe("echo", text);
        right += a && *a == text;
      }
    });
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(right.load(), 40);
}

// The pid of a running process named `name` whose parent is `parent`, or 0.
pid_t child_named(pid_t parent, const std::string& name) {
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const std::size_t open = line.find('('), close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent && state != 'Z' && line.substr(open + 1, close - open - 1) == name)
      return pid_t(std::stoi(line));
  }
  return 0;
}

// Whether `pid` has ended (gone, or a zombie waiting for whoever adopted it).
bool ended(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;
  return line.substr(line.rfind(')') + 2, 1) == "Z";
}

// A daemon killed with -9 in the middle of a read takes its reader with it (PR_SET_PDEATHSIG):
// no parser is left running on hostile bytes for no one.
TEST(ReaderProcess, TheReaderDiesWithItsDaemon) {
  const pid_t daemon = fork();
  ASSERT_GE(daemon, 0);
  if (daemon == 0) {
    (void)run_probe("wait");  // a reader that never ends by itself
    _exit(0);
  }
  pid_t reader = 0;
  for (int i = 0; i < 500 && reader == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    reader = child_named(daemon, kReaderName);
  }
  kill(daemon, SIGKILL);
  waitpid(daemon, nullptr, 0);
  ASSERT_NE(reader, 0) << "no reader was started";
  bool gone = false;
  for (int i = 0; i < 300 && !gone; ++i) {
    gone = ended(reader);
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(gone) << "reader " << reader << " outlived its daemon";
  if (!gone) kill(reader, SIGKILL);
}

TEST(ReaderProcess, AMissingReaderIsAClearError) {
  ASSERT_EQ(setenv("REEBDEX_READER", "/nonexistent/reebdex-reader", 1), 0);
  auto answer = run_probe("echo", "x");
  auto found = find_reader();
  unsetenv("REEBDEX_READER");
  ASSERT_FALSE(answer);
  EXPECT_EQ(answer.error().code, "reader_missing");
  EXPECT_NE(answer.error().message.find("/nonexistent/reebdex-reader"), std::string::npos);
  ASSERT_FALSE(found);
  EXPECT_EQ(found.error().code, "reader_missing");
  // Without the variable, the build's reader is found.
  auto build = find_reader();
  ASSERT_TRUE(build) << build.error().message;
  EXPECT_EQ(std::filesystem::path(*build).filename(), kReaderName);
}

TEST(ReaderProcess, ARefusedCommandLineIsAnInternalError) {
  auto answer = run_probe("no-such-probe");
  ASSERT_FALSE(answer);
  EXPECT_EQ(answer.error().code, "internal_error");
  EXPECT_NE(answer.error().message.find("command line"), std::string::npos);
}

}  // namespace
}  // namespace reebdex
