#include "reader/reader_probes.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/ptrace.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <future>
#include <new>
#include <stdexcept>

namespace reebdex {
namespace {

constexpr unsigned char kMask = 0x5A;

std::string outcome(long result) {
  if (result >= 0) return "allowed";
  const char* name = strerrorname_np(errno);
  return name ? name : std::to_string(errno);
}

std::string try_files() {
  const char* path = "/etc/hostname";
  struct stat s {};
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strcpy(address.sun_path, "/run/reebdex-probe.sock");
  std::string out;
  out += "open=" + outcome(syscall(SYS_open, path, O_RDONLY));
  out += " openat=" + outcome(syscall(SYS_openat, AT_FDCWD, path, O_RDONLY));
  out += " creat=" + outcome(syscall(SYS_creat, "/tmp/reebdex-probe", 0600));
  out += " stat=" + outcome(stat(path, &s));
  out += " socket_inet=" + outcome(socket(AF_INET, SOCK_STREAM, 0));
  out += " socket_unix=" + outcome(socket(AF_UNIX, SOCK_STREAM, 0));
  out += " connect=" + outcome(connect(0, reinterpret_cast<sockaddr*>(&address), sizeof address));
  return out;
}

// Bytes of the heap (the brk area): from the break down to the first page that is not mapped
// (madvise, allowed by the filter, fails with ENOMEM there).
std::string_view heap() {
  const std::uintptr_t page = std::uintptr_t(sysconf(_SC_PAGESIZE));
  const std::uintptr_t top = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(page - 1);
  std::uintptr_t bottom = top;
  while (bottom >= page && madvise(reinterpret_cast<void*>(bottom - page), page, MADV_NORMAL) == 0)
    bottom -= page;
  return {reinterpret_cast<const char*>(bottom), top - bottom};
}

// How often `bytes` hold `masked` unmasked (with `mask`) at some offset: the secret is never
// written out unmasked here, so that finding it means it was there before.
std::size_t count(std::string_view bytes, const std::string& masked, unsigned char mask) {
  if (masked.empty() || bytes.size() < masked.size()) return 0;
  std::size_t found = 0;
  for (std::size_t at = 0; at + masked.size() <= bytes.size(); ++at) {
    std::size_t k = 0;
    while (k < masked.size() && static_cast<unsigned char>(bytes[at + k]) ==
                                    (static_cast<unsigned char>(masked[k]) ^ mask))
      ++k;
    found += k == masked.size();
  }
  return found;
}

std::string scan_heap(const std::string& masked) {
  const std::string_view bytes = heap();
  return "heap_bytes=" + std::to_string(bytes.size()) +
         " secret=" + std::to_string(count(bytes, masked, kMask)) +
         " input=" + std::to_string(count(bytes, masked, 0));
}

std::size_t number(const std::string& input) {
  return std::size_t(std::stoull(input));
}

}  // namespace

std::optional<std::string> run_probe(std::string_view name, const std::string& input) {
  if (name == "files") return try_files();
  if (name == "heap") return scan_heap(input);
  if (name == "exec") {
    char* argv[] = {const_cast<char*>("/bin/true"), nullptr};
    execve("/bin/true", argv, argv + 1);
    return "execve returned: " + outcome(-1);
  }
  if (name == "fork") return "fork returned: " + outcome(fork());
  if (name == "ptrace") return "ptrace returned: " + outcome(ptrace(PTRACE_TRACEME, 0, 0, 0));
  // Signal 0: were the call allowed, it would only ask whether the daemon exists.
  if (name == "kill") return "kill returned: " + outcome(kill(getppid(), 0));
  if (name == "crash") {
    raise(SIGSEGV);
    return "survived SIGSEGV";
  }
  if (name == "throw") throw std::runtime_error("the probe throws");
  if (name == "spin") {
    volatile std::uint64_t turns = 0;
    for (;;) turns = turns + 1;
  }
  if (name == "wait") {
    std::promise<void> never;
    never.get_future().wait();
    return "woke up";
  }
  if (name == "allocate") {
    try {
      std::string big(number(input), 'x');
      return "allocated " + std::to_string(big.size());
    } catch (const std::bad_alloc&) {
      return std::string("bad_alloc");
    }
  }
  if (name == "answer") return std::string(number(input), 'x');
  if (name == "echo") return input;
  return std::nullopt;
}

}  // namespace reebdex
