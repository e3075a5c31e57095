// An LD_PRELOAD library for the daemon tests (never linked into reebdex): it stands in front of
// the C library's write, pwrite, pwrite64, fsync and fdatasync, and for calls on the index file
// (REEBDEX_FAULT_DB, and the same path with -wal or -journal) does what the control file
// (REEBDEX_FAULT_CONTROL) says, on one line:
//
//   fail CALLS N ENOSPC|EIO   the Nth such call and every later one fail with that errno
//   kill CALLS N              the process is killed (SIGKILL) just before the Nth such call
//
// where CALLS is `write` (writes of any of the three files), `sync` (their fsyncs) or `dbwrite`
// (writes of the database file itself only: a checkpoint copying pages from the WAL).
//
// N counts from 1 anew whenever the control file changes; with no control file every call goes
// through. Calls on any other file (logs, sockets) always go through, uncounted.
#include <dlfcn.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <string>

namespace {

enum class Call { write, sync };
enum class Calls { write, sync, dbwrite };
enum class Watched { no, database, other };  // other: its -wal or -journal

// What the control file says, and how many calls it has seen.
struct Plan {
  bool armed = false, kill = false;
  Calls calls = Calls::write;
  long nth = 0;
  int error = EIO;
  long seen = 0;
};

// The library's state: the files it watches and the plan in force. One per process by nature
// (an LD_PRELOAD library has no caller to own it).
struct Shim {
  std::mutex mutex;
  std::string db, control;
  struct stat control_seen {};
  bool control_existed = false;
  Plan plan;
};

Shim& shim() {
  static Shim* const kShim = [] {
    auto* s = new Shim();
    if (const char* db = std::getenv("REEBDEX_FAULT_DB")) s->db = db;
    if (const char* control = std::getenv("REEBDEX_FAULT_CONTROL")) s->control = control;
    return s;
  }();
  return *kShim;
}

Watched watched(const Shim& s, int fd) {
  if (s.db.empty()) return Watched::no;
  char path[4096];
  const std::string link = "/proc/self/fd/" + std::to_string(fd);
  const ssize_t n = ::readlink(link.c_str(), path, sizeof path - 1);
  if (n <= 0) return Watched::no;
  const std::string file(path, std::size_t(n));
  if (file == s.db) return Watched::database;
  return file == s.db + "-wal" || file == s.db + "-journal" ? Watched::other : Watched::no;
}

bool planned(Calls calls, Call call, Watched file) {
  switch (calls) {
    case Calls::write:
      return call == Call::write;
    case Calls::sync:
      return call == Call::sync;
    case Calls::dbwrite:
      return call == Call::write && file == Watched::database;
  }
  return false;
}

Plan parse_plan(const std::string& path) {
  Plan plan;
  std::ifstream in(path);
  std::string action, call, error;
  if (!(in >> action >> call >> plan.nth)) return plan;
  in >> error;
  plan.armed = action == "fail" || action == "kill";
  plan.kill = action == "kill";
  plan.calls = call == "sync" ? Calls::sync : call == "dbwrite" ? Calls::dbwrite : Calls::write;
  plan.error = error == "ENOSPC" ? ENOSPC : EIO;
  return plan;
}

bool same_file_state(const struct stat& a, const struct stat& b) {
  return a.st_ino == b.st_ino && a.st_size == b.st_size && a.st_mtim.tv_sec == b.st_mtim.tv_sec &&
         a.st_mtim.tv_nsec == b.st_mtim.tv_nsec;
}

// Re-reads the control file when it has changed (which restarts the count).
void refresh_plan(Shim& s) {
  struct stat now {};
  const bool exists = !s.control.empty() && ::stat(s.control.c_str(), &now) == 0;
  if (exists == s.control_existed && (!exists || same_file_state(now, s.control_seen))) return;
  s.control_existed = exists;
  s.control_seen = now;
  s.plan = exists ? parse_plan(s.control) : Plan();
}

// 0 to let the call through, else the errno it fails with; may not return (kill).
int verdict(int fd, Call call) {
  Shim& s = shim();
  const Watched file = watched(s, fd);
  if (file == Watched::no) return 0;
  std::lock_guard<std::mutex> lock(s.mutex);
  refresh_plan(s);
  if (!s.plan.armed || !planned(s.plan.calls, call, file)) return 0;
  if (++s.plan.seen < s.plan.nth) return 0;
  if (s.plan.kill) ::kill(::getpid(), SIGKILL);
  return s.plan.error;
}

template <class Function>
Function next_definition(const char* name) {
  return reinterpret_cast<Function>(::dlsym(RTLD_NEXT, name));
}

// The real call, unless the plan fails it (-1 and errno).
template <class Real, class... Arguments>
auto unless_failed(Call call, Real real, int fd, Arguments... arguments) {
  if (const int error = verdict(fd, call)) {
    errno = error;
    return decltype(real(fd, arguments...))(-1);
  }
  return real(fd, arguments...);
}

}  // namespace

extern "C" {

ssize_t write(int fd, const void* buffer, size_t size) {
  static const auto real = next_definition<ssize_t (*)(int, const void*, size_t)>("write");
  return unless_failed(Call::write, real, fd, buffer, size);
}

ssize_t pwrite(int fd, const void* buffer, size_t size, off_t offset) {
  static const auto real = next_definition<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite");
  return unless_failed(Call::write, real, fd, buffer, size, offset);
}

ssize_t pwrite64(int fd, const void* buffer, size_t size, off64_t offset) {
  static const auto real =
      next_definition<ssize_t (*)(int, const void*, size_t, off64_t)>("pwrite64");
  return unless_failed(Call::write, real, fd, buffer, size, offset);
}

int fsync(int fd) {
  static const auto real = next_definition<int (*)(int)>("fsync");
  return unless_failed(Call::sync, real, fd);
}

int fdatasync(int fd) {
  static const auto real = next_definition<int (*)(int)>("fdatasync");
  return unless_failed(Call::sync, real, fd);
}

}  // extern "C"
