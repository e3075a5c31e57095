#include "reader/reader_sandbox.h"

#include <fcntl.h>
#include <seccomp.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <initializer_list>
#include <memory>

#include "core/reading/reader_memory_limit.h"

#if defined(__SANITIZE_ADDRESS__)
#define REEBDEX_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define REEBDEX_UNDER_ASAN 1
#endif
#endif

#ifdef REEBDEX_UNDER_ASAN
// AddressSanitizer's shadow memory rules RLIMIT_AS out: the memory limit is its allocator's cap
// instead (1.5 GiB an allocation, as ChildLimits' default), past which an allocation fails at
// once rather than touching gigabytes.
extern "C" const char* __asan_default_options() {
  return "allocator_may_return_null=1:max_allocation_size_mb=1536";
}
#endif

namespace reebdex {
namespace {

bool limit(int resource, rlim_t soft, rlim_t hard) {
  const rlimit value{soft, hard};
  return setrlimit(resource, &value) == 0;
}

struct FilterReleaser {
  void operator()(void* filter) const { seccomp_release(filter); }
};

#ifdef REEBDEX_UNDER_ASAN
// The sanitizers' runtime (the fuzz build only) tests whether memory is readable by writing it
// into a pipe of its own (UBSan's vptr checks): it needs descriptors to make (and the calls that
// install_syscall_filter allows it).
constexpr rlim_t kMaxDescriptors = 16;
#else
constexpr rlim_t kMaxDescriptors = kAnswerDescriptor + 1;  // the four it holds, no new one
#endif

bool add(scmp_filter_ctx filter, std::uint32_t action, std::initializer_list<int> calls) {
  for (int call : calls)
    if (seccomp_rule_add(filter, action, call, 0) != 0) return false;
  return true;
}

}  // namespace

int contain_process(const ReaderCommand& command) {
  // SIGKILL when the thread of the daemon that started this process ends (it waits for this
  // process, so: when the daemon dies). A daemon that died before this line left an orphan,
  // whose parent is no longer the pid it was given.
  if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) return kReaderExitSandbox;
  if (getppid() != pid_t(command.parent)) return kReaderExitOrphaned;
  // The answer on descriptor 3, stdout onto stderr (/dev/null): whatever a library prints
  // goes nowhere, never into the answer.
  if (dup2(STDOUT_FILENO, kAnswerDescriptor) != kAnswerDescriptor ||
      dup2(STDERR_FILENO, STDOUT_FILENO) != STDOUT_FILENO)
    return kReaderExitSandbox;
#ifndef REEBDEX_UNDER_ASAN
  // Measured before RLIMIT_NOFILE: reading /proc/self/statm takes a fifth descriptor, which that
  // limit refuses (measured after it, it read 0, and the limit was the allowance alone).
  const std::uint64_t mapped = mapped_bytes_now();
#endif
  bool limited = limit(RLIMIT_CORE, 0, 0) && limit(RLIMIT_FSIZE, 0, 0) &&
                 limit(RLIMIT_NOFILE, kMaxDescriptors, kMaxDescriptors) &&
                 limit(RLIMIT_CPU, command.cpu_seconds, command.cpu_seconds + 1);
#ifndef REEBDEX_UNDER_ASAN
  // On top of what this process maps now (its code and libraries, which do not grow with the
  // input), so that the allowance the daemon gives is the parse's own.
  if (command.memory_bytes > 0) {
    const std::uint64_t address_space = mapped + command.memory_bytes;
    limited = limited && limit(RLIMIT_AS, address_space, address_space);
  }
#endif
  return limited ? 0 : kReaderExitSandbox;
}

std::optional<std::string> read_input(std::uint64_t bytes) {
  std::string input(bytes, '\0');
  std::size_t have = 0;
  while (have < input.size()) {
    const ssize_t n = read(STDIN_FILENO, input.data() + have, input.size() - have);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::nullopt;
    have += std::size_t(n);
  }
  close(STDIN_FILENO);  // nothing more is read: the parse has no input but these bytes
  return input;
}

// What the parse may call: what strace saw the reader call after the filter's place on every
// glTF, GLB, 3MF, Collada and FBX file of the formats test set and of the fuzz corpus, and what
// glibc's own failure paths need (docs/pipeline.md, Reading):
// - memory: brk, mmap, munmap (seen), mremap, mprotect, madvise (malloc's large reallocs,
//   trimming and arenas);
// - futex (seen: libstdc++'s locks and call_once);
// - write on descriptors 1 (stdout, now /dev/null), 2 (/dev/null) and 3 (the answer) only;
// - exit, exit_group, rt_sigreturn; rt_sigprocmask and tgkill on itself only (abort() and raise():
//   a failed assertion in a library is a SIGABRT rather than a SIGSYS);
// - getpid, gettid, getppid, getuid, getrandom (seen: lib3mf's UUIDs, through libuuid, which
//   seeds from them); clock_gettime, gettimeofday (when not answered by the vDSO).
// Denied with EACCES, so that a library asked to open something reports an error: open,
// openat (seen: a glTF's buffer file, lib3mf's localtime() reading /etc/localtime), openat2,
// creat, the stat-like calls (stat, lstat, newfstatat, statx, access, faccessat, faccessat2,
// readlink, readlinkat), socket, socketpair, connect. Anything else (execve, fork, clone,
// ptrace, kill, bind, ioctl, ...) kills the process with SIGSYS: no new process, no debugger,
// no network, no descriptor made.
bool install_syscall_filter() {
  std::unique_ptr<void, FilterReleaser> filter(seccomp_init(SCMP_ACT_KILL_PROCESS));
  if (!filter) return false;
  scmp_filter_ctx f = filter.get();
  const bool rules =
      add(f, SCMP_ACT_ALLOW,
          {SCMP_SYS(brk), SCMP_SYS(mmap), SCMP_SYS(munmap), SCMP_SYS(mremap), SCMP_SYS(mprotect),
           SCMP_SYS(madvise), SCMP_SYS(futex), SCMP_SYS(exit), SCMP_SYS(exit_group),
           SCMP_SYS(rt_sigreturn), SCMP_SYS(rt_sigprocmask), SCMP_SYS(getpid), SCMP_SYS(gettid),
           SCMP_SYS(clock_gettime), SCMP_SYS(gettimeofday), SCMP_SYS(getrandom), SCMP_SYS(getuid),
           SCMP_SYS(getppid)}) &&
      add(f, SCMP_ACT_ERRNO(EACCES),
          {SCMP_SYS(open), SCMP_SYS(openat), SCMP_SYS(openat2), SCMP_SYS(creat), SCMP_SYS(stat),
           SCMP_SYS(lstat), SCMP_SYS(newfstatat), SCMP_SYS(statx), SCMP_SYS(access),
           SCMP_SYS(faccessat), SCMP_SYS(faccessat2), SCMP_SYS(readlink), SCMP_SYS(readlinkat),
           SCMP_SYS(socket), SCMP_SYS(socketpair), SCMP_SYS(connect)}) &&
      seccomp_rule_add(f, SCMP_ACT_ALLOW, SCMP_SYS(tgkill), 1,
                       SCMP_A0(SCMP_CMP_EQ, scmp_datum_t(getpid()), 0)) == 0;
  if (!rules) return false;
#ifdef REEBDEX_UNDER_ASAN
  // Sanitizer builds: the runtime's pipe, written and closed (see kMaxDescriptors).
  if (!add(f, SCMP_ACT_ALLOW,
           {SCMP_SYS(pipe), SCMP_SYS(pipe2), SCMP_SYS(close), SCMP_SYS(write),
            SCMP_SYS(sigaltstack), SCMP_SYS(rt_sigaction), SCMP_SYS(sched_yield),
            SCMP_SYS(getrlimit), SCMP_SYS(prlimit64)}))
    return false;
#else
  for (int fd : {STDOUT_FILENO, STDERR_FILENO, kAnswerDescriptor})
    if (seccomp_rule_add(f, SCMP_ACT_ALLOW, SCMP_SYS(write), 1,
                         SCMP_A0(SCMP_CMP_EQ, scmp_datum_t(fd), 0)) != 0)
      return false;
#endif
  return seccomp_load(f) == 0;  // also sets PR_SET_NO_NEW_PRIVS (libseccomp's default)
}

}  // namespace reebdex
