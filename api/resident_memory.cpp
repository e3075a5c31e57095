#include "api/resident_memory.h"

#include <unistd.h>

#include <cstdio>

namespace reebdex {

std::size_t resident_memory_bytes() {
  FILE* statm = std::fopen("/proc/self/statm", "r");
  if (!statm) return 0;
  unsigned long size_pages = 0, resident_pages = 0;
  const int read = std::fscanf(statm, "%lu %lu", &size_pages, &resident_pages);
  std::fclose(statm);
  if (read != 2) return 0;
  return std::size_t(resident_pages) * std::size_t(::sysconf(_SC_PAGESIZE));
}

}  // namespace reebdex
