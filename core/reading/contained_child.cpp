#include "core/reading/contained_child.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

#if defined(__SANITIZE_ADDRESS__)
#define REEBDEX_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define REEBDEX_UNDER_ASAN 1
#endif
#endif
#ifdef REEBDEX_UNDER_ASAN
#include <sanitizer/common_interface_defs.h>
#endif

namespace reebdex {
namespace {

using Clock = std::chrono::steady_clock;

// Exit codes of the child that are not an answer.
constexpr int kExitThrew = 70;
constexpr int kExitWriteFailed = 71;

bool write_all(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    ssize_t written = write(fd, data, n);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return false;
    data += written;
    n -= std::size_t(written);
  }
  return true;
}

// The child's side: limits, then the work, then the answer, then _exit (no destructors, no
// atexit handlers of the parent's, no flushing of stdio buffers copied from the parent).
[[noreturn]] void run_child(int answer_fd, const std::function<std::string()>& work,
                            const ChildLimits& limits) {
  // Only the answer pipe stays open: a descriptor of the parent's (a client socket, another
  // child's pipe) must not be kept alive by this process.
  if (answer_fd > 3) close_range(3, unsigned(answer_fd) - 1, 0);
  close_range(unsigned(answer_fd) + 1, ~0U, 0);
  int null_fd = open("/dev/null", O_RDWR | O_CLOEXEC);
  if (null_fd >= 0) {
    dup2(null_fd, 0);
    dup2(null_fd, 1);  // a library that prints must not write into the daemon's output
    if (null_fd > 2) close(null_fd);
  }
  // The forking thread's signal mask and handlers are the daemon's: defaults, so that the
  // limits' signals kill.
  sigset_t all;
  sigemptyset(&all);
  sigprocmask(SIG_SETMASK, &all, nullptr);
  // Crash signals too: a handler of the parent's (a sanitizer's, libFuzzer's) must not run its
  // crash reporting in the child; the parent reports the death.
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGALRM, SIGXCPU, SIGSEGV, SIGBUS, SIGFPE, SIGILL,
                SIGABRT, SIGTRAP, SIGSYS})
    signal(s, SIG_DFL);
#ifdef REEBDEX_UNDER_ASAN
  __sanitizer_set_death_callback(nullptr);  // libFuzzer's would save the input as its own crash
#endif
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  rlimit none{0, 0};
  setrlimit(RLIMIT_CORE, &none);
#ifndef REEBDEX_UNDER_ASAN
  rlimit memory{limits.memory_bytes, limits.memory_bytes};
  setrlimit(RLIMIT_AS, &memory);
#endif
  rlimit cpu{rlim_t(limits.cpu_seconds), rlim_t(limits.cpu_seconds) + 1};
  setrlimit(RLIMIT_CPU, &cpu);
  alarm(unsigned(std::ceil(limits.wall_seconds)) + 1);
  std::string answer;
  try {
    answer = work();
  } catch (...) {
    _exit(kExitThrew);
  }
  const std::uint64_t length = answer.size();
  if (!write_all(answer_fd, reinterpret_cast<const char*>(&length), sizeof length) ||
      !write_all(answer_fd, answer.data(), answer.size()))
    _exit(kExitWriteFailed);
  _exit(0);
}

Error crashed(const std::string& how) {
  return make_error("mesh_reader_crashed",
                    "the file could not be read: the reader " + how +
                        " (the file is malformed or hostile; the server is unaffected)");
}

// Why the child ended without a whole answer, from its wait status.
Error ended_early(int status, const ChildLimits& limits) {
  if (WIFSIGNALED(status)) {
    const int s = WTERMSIG(status);
    if (s == SIGXCPU)
      return make_error("mesh_reader_limit", "the file could not be read within the reader's " +
                                                 std::to_string(limits.cpu_seconds) +
                                                 " s CPU time limit");
    if (s == SIGKILL)
      return make_error("mesh_reader_limit",
                        "the reader was killed (past its CPU time limit, or the system ran out "
                        "of memory)");
    if (s == SIGALRM)
      return make_error("mesh_reader_limit",
                        "the reader did not finish within its wall time limit");
    return crashed("crashed (signal " + std::to_string(s) + ")");
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == kExitThrew)
    return crashed("failed (an exception escaped it)");
  return crashed("exited without an answer (status " +
                 std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
}

int reap(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// Reads the length-prefixed answer from the non-blocking `fd` until it is whole, the pipe ends,
// the child dies, or a deadline passes. The child is reaped in every case.
class AnswerReader {
 public:
  AnswerReader(pid_t pid, int fd, const ChildLimits& limits, const AnalysisDeadline* deadline)
      : pid_(pid), fd_(fd), limits_(limits), deadline_(deadline) {}

  Result<std::string> read() {
    const auto give_up_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                               std::chrono::duration<double>(limits_.wall_seconds));
    for (;;) {
      if (auto done = drain()) return finish(*done);
      if (deadline_) {
        if (auto reached = deadline_->reached()) return stop(*reached);
      }
      if (Clock::now() >= give_up_at)
        return stop(
            make_error("mesh_reader_limit",
                       "the file could not be read within the reader's wall time limit of " +
                           std::to_string(int(limits_.wall_seconds)) + " s"));
      pollfd p{fd_, POLLIN, 0};
      poll(&p, 1, 20);  // short slices: the deadline's hook (a closed client) is polled too
      int status = 0;
      if (!exited_ && waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        status_ = status;
      }
      if (exited_) {
        if (auto done = drain()) return finish(*done);
        return ended_early(status_, limits_);  // exited, and the pipe holds no whole answer
      }
    }
  }

 private:
  enum class Drained { whole, ended };

  // Reads what the pipe holds now; whole answer or end of pipe, or nothing yet.
  std::optional<Drained> drain() {
    char buffer[1 << 16];
    for (;;) {
      if (have_length_ && answer_.size() == length_) return Drained::whole;
      std::size_t want = sizeof buffer;
      if (!have_length_)
        want = sizeof length_ - prefix_size_;
      else
        want = std::min<std::uint64_t>(want, length_ - answer_.size());
      ssize_t n = ::read(fd_, buffer, want);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return std::nullopt;  // EAGAIN: nothing more for now
      if (n == 0) return Drained::ended;
      if (!have_length_) {
        std::memcpy(reinterpret_cast<char*>(&length_) + prefix_size_, buffer, std::size_t(n));
        prefix_size_ += std::size_t(n);
        if (prefix_size_ == sizeof length_) {
          have_length_ = true;
          if (length_ > limits_.max_answer_bytes) {
            too_long_ = true;
            return Drained::ended;
          }
        }
      } else {
        answer_.append(buffer, std::size_t(n));
      }
    }
  }

  Result<std::string> finish(Drained how) {
    if (how == Drained::whole && !too_long_) {
      kill(pid_, SIGKILL);  // it has answered; whatever it does now does not matter
      if (!exited_) reap(pid_);
      return std::move(answer_);
    }
    if (too_long_)
      return stop(crashed("announced an answer of " + std::to_string(length_) +
                          " bytes, more than the caps allow"));
    // The pipe ended early: the child is exiting (or has exited); its status says why.
    if (!exited_) status_ = reap(pid_);
    exited_ = true;
    return ended_early(status_, limits_);
  }

  Error stop(Error why) {
    if (!exited_) {
      kill(pid_, SIGKILL);
      reap(pid_);
      exited_ = true;
    }
    return why;
  }

  pid_t pid_;
  int fd_;
  const ChildLimits& limits_;
  const AnalysisDeadline* deadline_;
  std::uint64_t length_ = 0;
  std::size_t prefix_size_ = 0;
  bool have_length_ = false, too_long_ = false, exited_ = false;
  int status_ = 0;
  std::string answer_;
};

}  // namespace

Result<std::string> run_in_child(const std::function<std::string()>& work,
                                 const ChildLimits& limits, const AnalysisDeadline* deadline) {
  int fds[2];
  // O_CLOEXEC: a program another thread executes meanwhile does not inherit the pipe.
  if (pipe2(fds, O_CLOEXEC) != 0)
    return make_error("internal_error",
                      std::string("cannot create a pipe: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) {
    const int e = errno;
    close(fds[0]);
    close(fds[1]);
    return make_error("internal_error",
                      std::string("cannot start the reader process: ") + std::strerror(e));
  }
  if (pid == 0) {
    close(fds[0]);
    run_child(fds[1], work, limits);
  }
  close(fds[1]);
  fcntl(fds[0], F_SETFL, fcntl(fds[0], F_GETFL) | O_NONBLOCK);
  Result<std::string> answer = AnswerReader(pid, fds[0], limits, deadline).read();
  close(fds[0]);
  return answer;
}

}  // namespace reebdex
