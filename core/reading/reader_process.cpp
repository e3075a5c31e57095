#include "core/reading/reader_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "core/reading/reader_location.h"

namespace reebdex {
namespace {

using Clock = std::chrono::steady_clock;

Error crashed(const std::string& how) {
  return make_error("mesh_reader_crashed",
                    "the file could not be read: the reader " + how +
                        " (the file is malformed or hostile; the server is unaffected)");
}

Error broken_reader(const std::string& why) {
  return make_error("internal_error", "the asset formats' reader " + why);
}

// Why the reader ended without a whole answer, from its wait status.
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
    if (s == SIGSYS)
      return crashed(
          "was stopped by its sandbox (it tried a system call that reading a file "
          "never needs)");
    return crashed("crashed (signal " + std::to_string(s) + ")");
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  switch (code) {
    case kReaderExitThrew:
      return crashed("failed (an exception escaped it)");
    case kReaderExitMemory:
      return make_error("mesh_reader_limit",
                        "the file could not be read within the reader's "
                        "memory limit");
    case kReaderExitUsage:
      return broken_reader("refused its command line (a reader of another version?)");
    case kReaderExitSandbox:
      return broken_reader("could not set up its sandbox (limits or seccomp filter)");
    case kReaderExitInput:
      return broken_reader("did not receive the whole file");
    default:
      return crashed("exited without an answer (status " + std::to_string(code) + ")");
  }
}

int reap(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// Feeds `input` to the reader's stdin and reads its length-prefixed answer, both non-blocking,
// until the answer is whole, the pipe ends, the reader dies, or a deadline passes. The reader is
// reaped in every case; the descriptors are the caller's.
class ReaderSession {
 public:
  ReaderSession(pid_t pid, int to_reader, int from_reader, std::string_view input,
                const ChildLimits& limits, const AnalysisDeadline* deadline)
      : pid_(pid),
        to_reader_(to_reader),
        fd_(from_reader),
        input_(input),
        limits_(limits),
        deadline_(deadline) {}
  // Reaped on every way out, an exception included (an answer too large for this process).
  ~ReaderSession() { (void)stop(Error{}); }
  ReaderSession(const ReaderSession&) = delete;
  ReaderSession& operator=(const ReaderSession&) = delete;

  Result<std::string> run() {
    const auto give_up_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                               std::chrono::duration<double>(limits_.wall_seconds));
    for (;;) {
      feed();
      if (auto done = drain()) return finish(*done);
      if (deadline_) {
        if (auto reached = deadline_->reached()) return stop(*reached);
      }
      if (Clock::now() >= give_up_at)
        return stop(
            make_error("mesh_reader_limit",
                       "the file could not be read within the reader's wall time limit of " +
                           std::to_string(int(limits_.wall_seconds)) + " s"));
      pollfd p[2] = {{fd_, POLLIN, 0}, {fed_all() ? -1 : to_reader_, POLLOUT, 0}};
      poll(p, 2, 20);  // short slices: the deadline's hook (a closed client) is polled too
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

  bool fed_all() const { return stopped_feeding_ || written_ == input_.size(); }

  // Writes what the socket takes now. A reader that stops reading (it died) ends the feeding:
  // its wait status says why.
  void feed() {
    while (!fed_all()) {
      const std::size_t want = std::min<std::size_t>(input_.size() - written_, 1 << 20);
      const ssize_t n =
          send(to_reader_, input_.data() + written_, want, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
      if (n <= 0) {
        stopped_feeding_ = true;
        return;
      }
      written_ += std::size_t(n);
    }
  }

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
      (void)stop(Error{});  // it has answered; whatever it does now does not matter
      return std::move(answer_);
    }
    if (too_long_)
      return stop(crashed("announced an answer of " + std::to_string(length_) +
                          " bytes, more than the caps allow"));
    // The pipe ended early: the reader is exiting (or has exited); its status says why.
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
  int to_reader_;
  int fd_;
  std::string_view input_;
  const ChildLimits& limits_;
  const AnalysisDeadline* deadline_;
  std::size_t written_ = 0;
  bool stopped_feeding_ = false;
  std::uint64_t length_ = 0;
  std::size_t prefix_size_ = 0;
  bool have_length_ = false, too_long_ = false, exited_ = false;
  int status_ = 0;
  std::string answer_;
};

// A descriptor closed when it goes out of scope.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() { close(fd_); }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

// The reader's descriptors: stdin and stdout are the given ends, stderr /dev/null, nothing else
// (closefrom: a descriptor of the daemon's without O_CLOEXEC, a client's socket, stays here).
// Signals: none blocked, every one at its default (the daemon ignores SIGPIPE and blocks SIGTERM).
Result<pid_t> spawn_reader(const std::string& path, const std::vector<std::string>& words,
                           int reader_stdin, int reader_stdout) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, reader_stdin, 0);
  posix_spawn_file_actions_adddup2(&actions, reader_stdout, 1);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addclosefrom_np(&actions, 3);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &all);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> argv = {const_cast<char*>(path.c_str())};
  for (const std::string& word : words) argv.push_back(const_cast<char*>(word.c_str()));
  argv.push_back(nullptr);
  char* no_environment[] = {nullptr};
  pid_t pid = 0;
  const int e = posix_spawn(&pid, path.c_str(), &actions, &attributes, argv.data(), no_environment);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  if (e != 0) return broken_reader("could not be started (" + path + "): " + std::strerror(e));
  return pid;
}

}  // namespace

Result<std::string> run_reader(ReaderCommand command, std::string_view input,
                               const ChildLimits& limits, const AnalysisDeadline* deadline) {
  Result<std::string> path = find_reader();
  if (!path) return path.error();
  command.memory_bytes = limits.memory_bytes;
  command.cpu_seconds = std::uint64_t(std::max(1, limits.cpu_seconds));
  command.input_bytes = input.size();
  command.parent = std::uint64_t(getpid());
  // O_CLOEXEC / SOCK_CLOEXEC: a program another thread starts meanwhile inherits neither.
  int sockets[2], pipe_ends[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0)
    return broken_reader(std::string("cannot have a socket pair: ") + std::strerror(errno));
  const Descriptor to_reader(sockets[0]);
  std::optional<Descriptor> reader_stdin(std::in_place, sockets[1]);
  if (pipe2(pipe_ends, O_CLOEXEC) != 0)
    return broken_reader(std::string("cannot have a pipe: ") + std::strerror(errno));
  const Descriptor from_reader(pipe_ends[0]);
  std::optional<Descriptor> reader_stdout(std::in_place, pipe_ends[1]);
  const Result<pid_t> pid =
      spawn_reader(*path, reader_arguments(command), reader_stdin->get(), reader_stdout->get());
  // The reader's ends are the reader's alone: with them closed here, its death is the end of
  // the pipe and an EPIPE on the socket.
  reader_stdin.reset();
  reader_stdout.reset();
  if (!pid) return pid.error();
  fcntl(from_reader.get(), F_SETFL, fcntl(from_reader.get(), F_GETFL) | O_NONBLOCK);
  return ReaderSession(*pid, to_reader.get(), from_reader.get(), input, limits, deadline).run();
}

}  // namespace reebdex
