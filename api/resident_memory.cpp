#include "api/resident_memory.h"

#include <unistd.h>

#include <cstdio>

namespace reebdex {
namespace {

// Pages resident, and of them shared (file-backed or shared memory), from /proc/self/statm.
struct ResidentPages {
  unsigned long resident = 0, shared = 0;
};

ResidentPages resident_pages() {
  ResidentPages pages;
  FILE* statm = std::fopen("/proc/self/statm", "r");
  if (!statm) return pages;
  unsigned long size = 0;
  if (std::fscanf(statm, "%lu %lu %lu", &size, &pages.resident, &pages.shared) != 3) pages = {};
  std::fclose(statm);
  return pages;
}

std::size_t in_bytes(unsigned long pages) {
  return std::size_t(pages) * std::size_t(::sysconf(_SC_PAGESIZE));
}

}  // namespace

std::size_t resident_memory_bytes() {
  return in_bytes(resident_pages().resident);
}

std::size_t resident_file_memory_bytes() {
  return in_bytes(resident_pages().shared);
}

}  // namespace reebdex
